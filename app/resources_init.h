#pragma once

namespace swarmtrack {

// Registers the icons of resources/resources.qrc. The qrc is compiled into
// a static library, so its initializer must be referenced explicitly. Safe to
// call more than once.
void InitResources();

}  // namespace swarmtrack
