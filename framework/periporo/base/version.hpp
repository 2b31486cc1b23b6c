#pragma once

namespace periporo {
const char* version();  // "0.1.0"
}
