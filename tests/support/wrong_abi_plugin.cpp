// A library that looks like a periporo plugin but was "built" for another plugin ABI
// version: the loader must refuse it without calling its registration.
#include <cstdlib>

namespace periporo {
struct Registry;
}

extern "C" __attribute__((visibility("default"))) int periporo_plugin_abi_version() { return 999; }
extern "C" __attribute__((visibility("default"))) void periporo_plugin_register(periporo::Registry&) {
  std::abort();  // never reached: the ABI check comes first
}
