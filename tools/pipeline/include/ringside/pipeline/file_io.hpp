// Forwarding header: the pipeline is split by stage (docs/index.md, "Layout"); include
// ringside/infra/file_io.hpp instead. Kept only for sources not yet moved to the stage headers.
#pragma once
#include "ringside/infra/file_io.hpp"
