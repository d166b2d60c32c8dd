#include "FitJson.h"

namespace tapsim {

nlohmann::json fitReportJson(const FitReport& r) {
    nlohmann::json params = nlohmann::json::object();
    for (const auto& p : r.parameters) {
        nlohmann::json j = {{"value", p.value}, {"unit", p.unit}, {"fixed", p.fixed}};
        if (!p.fixed) j["error"] = p.error;
        if (p.bootstrapError) j["bootstrap_error"] = *p.bootstrapError;
        params[p.name] = j;
    }
    nlohmann::json out = {
        {"model", r.model},
        {"equation", r.equation},
        {"method", r.method},
        {"converged", r.converged},
        {"message", r.message},
        {"parameters", params},
        {"covariance", {{"order", r.covarianceOrder}, {"matrix", r.covariance}}},
        {"chi2", r.chi2},
        {"chi2_per_dof", r.chi2PerDof},
        {"dof", r.dof},
        {"range", {{"x_min", r.xMin}, {"x_max", r.xMax}, {"points", r.points}}},
        {"runs", r.runs},
        {"weights", r.weights},
        {"iterations", r.iterations},
        {"bootstrap", {{"replicas", r.bootstrapReplicas}, {"converged", r.bootstrapConverged}}},
        {"notes", r.notes},
        {"cpu_seconds", r.cpuSeconds},
    };
    return out;
}

}  // namespace tapsim
