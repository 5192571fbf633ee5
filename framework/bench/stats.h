#pragma once
/// @file
/// Internal to framework/bench: the pooled row "all" of a report, from the records or from per-group summaries.
/// The per-group statistics themselves (GroupSummary, Summarize, Percentile) are public, in dexplan/bench/report.h.

#include <vector>

#include "dexplan/bench/report.h"
#include "dexplan/bench/results.h"

namespace dexplan::bench {

/// The pooled row "all". Pooled from per-group summaries, the median memory over all runs is unknown (the other
/// medians are optionals and say so themselves).
struct PooledSummary {
  GroupSummary summary;
  bool median_memory_known = true;
};

/// Every record as one group "all": exact medians and percentiles.
PooledSummary PoolRecords(const std::vector<RunRecord>& records);

/// Counts, rates and maxima pool exactly; medians and percentiles only when one group holds every value they are
/// taken over.
PooledSummary PoolSummaries(const std::vector<GroupSummary>& groups);

}  // namespace dexplan::bench
