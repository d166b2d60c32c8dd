#include "FitJson.h"

#include <algorithm>
#include <cmath>

#include "Errors.h"
#include "JsonReader.h"

namespace tapsim {

nlohmann::json fitReportJson(const FitReport& r) {
    nlohmann::json params = nlohmann::json::object();
    for (const auto& p : r.parameters) {
        nlohmann::json j = {{"value", p.value}, {"unit", p.unit}, {"fixed", p.fixed}};
        if (p.measured) j["measured"] = true;
        if (!p.fixed || p.measured) j["error"] = p.error;
        if (p.bootstrapError) j["bootstrap_error"] = *p.bootstrapError;
        params[p.name] = j;
    }
    nlohmann::json out = {
        {"model", r.model},
        {"equation", r.equation},
        {"method", r.method},
        {"units", r.units},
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

nlohmann::json readFitResult(const std::string& path) {
    const auto j = readJsonFile(path);
    auto refuse = [&](const std::string& what) {
        throw InputError(path + ": not a fit result (the JSON `fit --out` writes): " + what);
    };
    if (!j.is_object()) refuse("expected an object");
    const auto& laws = lawNames();
    if (!j.contains("model") || !j["model"].is_string() ||
        std::find(laws.begin(), laws.end(), j["model"].get<std::string>()) == laws.end())
        refuse("key model: expected the name of a law (see fit --help)");
    if (!j.contains("converged") || !j["converged"].is_boolean()) refuse("key converged: expected true or false");
    if (!j.contains("message") || !j["message"].is_string()) refuse("key message: expected a text");
    if (!j.contains("parameters") || !j["parameters"].is_object() || j["parameters"].empty())
        refuse("key parameters: expected an object of parameters");
    for (const auto& [name, p] : j["parameters"].items()) {
        if (!p.is_object()) refuse("parameters." + name + ": expected an object");
        for (const char* key : {"value", "error", "bootstrap_error"})
            if (p.contains(key) && !p[key].is_number() && !p[key].is_null())
                refuse("parameters." + name + "." + key + ": expected a number, got " + p[key].dump());
        for (const char* key : {"error", "bootstrap_error"})
            if (p.contains(key) && p[key].is_number() && p[key].get<double>() < 0)
                refuse("parameters." + name + "." + key + ": expected an error (0 or more), got " + p[key].dump());
        if (!p.contains("value")) refuse("parameters." + name + ": has no value");
        for (const char* key : {"fixed", "measured"})
            if (p.contains(key) && !p[key].is_boolean())
                refuse("parameters." + name + "." + key + ": expected true or false, got " + p[key].dump());
    }
    if (!j.contains("runs") || !j["runs"].is_number_integer() || j["runs"].get<long long>() < 0 ||
        j["runs"].get<long long>() > 1000000000)
        refuse("key runs: expected the number of runs fitted (an integer, 0 or more)");
    for (const char* key : {"chi2", "chi2_per_dof"})
        if (j.contains(key) && !j[key].is_null() && !(j[key].is_number() && j[key].get<double>() >= 0))
            refuse(std::string("key ") + key + ": expected a number, 0 or more, got " + j[key].dump());
    if (j.contains("dof") && !(j["dof"].is_number_integer() && j["dof"].get<long long>() >= 0))
        refuse("key dof: expected the degrees of freedom (an integer, 0 or more), got " + j["dof"].dump());
    if (j.contains("notes") && (!j["notes"].is_array() || !std::all_of(j["notes"].begin(), j["notes"].end(),
                                                                      [](const auto& n) { return n.is_string(); })))
        refuse("key notes: expected a list of texts");
    return j;
}

const nlohmann::json& parameterOf(const nlohmann::json& result, const std::string& name, const std::string& path) {
    const auto& p = result["parameters"];
    if (!p.contains(name)) {
        std::string names;
        for (const auto& [n, v] : p.items()) names += (names.empty() ? "" : ", ") + n;
        throw InputError(path + ": parameters." + name + ": missing (this " + result["model"].get<std::string>() +
                         " fit has " + names + ")");
    }
    return p[name];
}

double fitParameter(const nlohmann::json& parameter, const std::string& key, const std::string& what) {
    if (!parameter.contains(key) || parameter[key].is_null()) {
        if (key == "value") throw InputError(what + ": has no value (NaN)");
        return std::nan("");
    }
    return parameter[key].get<double>();
}

}  // namespace tapsim
