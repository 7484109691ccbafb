#include "app/resources_init.h"

#include <QtGlobal>

static void InitSwarmTrackResources() { Q_INIT_RESOURCE(resources); }

namespace swarmtrack {

void InitResources() {
  static const bool initialized = [] {
    InitSwarmTrackResources();
    return true;
  }();
  (void)initialized;
}

}  // namespace swarmtrack
