// SPDX-License-Identifier: BSD-3-Clause
#include "report/figures/data_json.hpp"

namespace quartic::report::detail {

Json cases_data(Json::Object head, int samples, int markers, double tolerance, Json cases) {
    Json data = Json::object(std::move(head));
    data.set("samples", samples);
    data.set("markers", markers);
    data.set("tolerance", tolerance);
    data.set("cases", std::move(cases));
    return data;
}

Json state_json(double x0, double v0) { return Json::object({{"x0", x0}, {"v0", v0}}); }

Json vec_json(const std::array<double, 3>& v) { return Json::array({v[0], v[1], v[2]}); }

Json numbers_json(const std::vector<double>& v) {
    Json a = Json::array();
    for (double x : v) a.push_back(x);
    return a;
}

}  // namespace quartic::report::detail
