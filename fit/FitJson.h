// The JSON form of a fit report (fit/README.md, "Output").
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "Laws.h"

namespace tapsim {

nlohmann::json fitReportJson(const FitReport& report);

// A fit result file as fitReportJson writes it (fit/README.md, "Output"):
// an object with "model" (one of lawNames()), "converged" (true or false),
// "message" (text), "parameters" (an object of parameters, each an object
// whose "value", "error" and "bootstrap_error" are numbers, the errors 0 or
// more, or null where NaN), "runs" (an integer, 0 or more), if any, "notes"
// (texts) and, where present, "chi2" and "chi2_per_dof" (numbers 0 or more,
// or null) and "dof" (an integer, 0 or more). (Every number is finite: the
// JSON reader refuses one beyond a double.)
// InputError naming the file and what is wrong otherwise.
nlohmann::json readFitResult(const std::string& path);

// Parameter `name` of a result read by readFitResult from `path`: InputError
// naming the file when the result has no such parameter.
const nlohmann::json& parameterOf(const nlohmann::json& result, const std::string& name, const std::string& path);

// A number of a parameter of a result read by readFitResult: "value" (an
// InputError naming `what` when it is null) or "error" (NaN for a fixed
// parameter, which has none, unless it is measured: fit/Laws.h).
double fitParameter(const nlohmann::json& parameter, const std::string& key, const std::string& what);

}  // namespace tapsim
