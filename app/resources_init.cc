#include "app/resources_init.h"

#include <QtGlobal>

static void InitSwarmTrackResources() { Q_INIT_RESOURCE(resources); }

namespace swarmtrack {

void InitResources() { InitSwarmTrackResources(); }

}  // namespace swarmtrack
