// Scene parameters: <parameters H="17" angle="24" run="H / tan(angle*deg)"/> defines
// named numbers (each an expression of those before it), and every other attribute of
// the scene may use them as ${expression}. Overrides reach them like any attribute
// (--set parameters.H=20), so one scene file covers a family of geometries.
// Internal to scene/*.cpp.
#pragma once

#include <string>

#include "periporo/scene/xml_document.hpp"

namespace periporo {

// Evaluates <parameters> and replaces every ${...} in the other elements' attributes by
// its value (17 significant digits). Throws InputError naming the element, attribute and
// what is wrong.
void expand_scene_parameters(XmlDocument& doc);

}  // namespace periporo
