#pragma once
// The experiments' pictures: what each chart shows, built from the results (plot.h draws them).

#include <span>
#include <vector>

#include "experiment/adapt_experiment.h"
#include "experiment/plays_experiment.h"
#include "experiment/plot.h"

namespace playmaker::app::experiment {

// Table 2 as grouped bars: a group per defender, a bar per play with its 95 % interval, the
// paper's value as a marker.
[[nodiscard]] BarChart table2_chart(const PlaysResult& r);

// The paper's Figure 1: one ESR panel per report (between the random and best bounds), then the
// selection probabilities of the first report's plays.
[[nodiscard]] std::vector<LineChart> figure1_panels(std::span<const AdaptReport> reports);

// The rule comparison: a panel per defender, the ESR of every rule (curves[d][k], kRules order).
[[nodiscard]] std::vector<LineChart> comparison_panels(
    const SuccessTable& table, std::span<const Defender> defenders,
    const std::vector<std::vector<AdaptCurve>>& curves);

// Online against table-driven: the online ESR (each trial, and its 10-trial moving average)
// beside the table-driven curve, then the online selection probabilities.
[[nodiscard]] std::vector<LineChart> online_panels(const AdaptReport& online,
                                                   const AdaptReport& table_driven);

}  // namespace playmaker::app::experiment
