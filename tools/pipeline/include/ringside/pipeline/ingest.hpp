// Forwarding header: the pipeline is split by stage (docs/index.md, "Layout"); include
// ringside/mocap/ingest.hpp instead. Kept only for sources not yet moved to the stage headers.
#pragma once
#include "ringside/mocap/ingest.hpp"
