// visitParams: the one walk over every key of SmartConfig (section by section, in print order),
// which the JSON reader, the JSON writer and `smart config`'s description all use.
#pragma once

#include "config/param_visitor.h"
#include "config/smart_config.h"

namespace smart {

void visitParams(ParamVisitor& visitor, SmartConfig& config);
// The camera model's keys (config section camera.model, and a `--camera FILE`).
void visitCameraModel(ParamVisitor& visitor, CameraModelParams& params);

}  // namespace smart
