// Camera and Projector moved to core (photic/core/Camera.h) so that every
// stage may reach them (docs/architecture.md, "Stage order"). This header
// only forwards, for code not yet moved to the new path; new code includes
// photic/core/Camera.h.
#pragma once
#include "photic/core/Camera.h"
