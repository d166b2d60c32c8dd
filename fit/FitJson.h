// The JSON form of a fit report (fit/README.md, "Output").
#pragma once

#include <nlohmann/json.hpp>

#include "Laws.h"

namespace tapsim {

nlohmann::json fitReportJson(const FitReport& report);

}  // namespace tapsim
