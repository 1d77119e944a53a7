#include "plan/search_priorities.h"

#include <algorithm>
#include <utility>

namespace fleetbed::search {

namespace {

// A blocker is taken to matter when it rejected at least this share of what the vehicle's
// worst blocker rejected: the search brushes past many vehicles, few stop it.
constexpr double kBlockerShare = 0.1;

// The priorities learnt so far: before[a][b] when a must be planned before b.
class PartialOrder {
 public:
  explicit PartialOrder(std::size_t count) : before_(count, std::vector<char>(count, 0)) {}

  // True if a comes before b, directly or through others.
  bool precedes(std::size_t a, std::size_t b) const {
    std::vector<char> seen(before_.size(), 0);
    std::vector<std::size_t> stack{a};
    while (!stack.empty()) {
      const std::size_t v = stack.back();
      stack.pop_back();
      for (std::size_t w = 0; w < before_.size(); ++w)
        if (before_[v][w] && !seen[w]) {
          if (w == b) return true;
          seen[w] = 1;
          stack.push_back(w);
        }
    }
    return false;
  }

  // Adds a before b and moves a, with those that must precede it and stand between b and a,
  // to just before b, in their order: every priority learnt before still holds. False (and
  // nothing changed) if b must already precede a, or a already stands before b.
  bool put_before(std::size_t a, std::size_t b, std::vector<std::size_t>& order) {
    if (a == b || precedes(b, a)) return false;
    before_[a][b] = 1;
    const auto at_b = std::find(order.begin(), order.end(), b);
    const auto at_a = std::find(order.begin(), order.end(), a);
    if (at_a < at_b) return false;
    // stable_partition keeps both groups in their order: [b, a] split into those that
    // must come first (a and its predecessors) and the rest.
    std::stable_partition(at_b, at_a + 1, [&](std::size_t v) { return v == a || precedes(v, a); });
    return true;
  }

 private:
  std::vector<std::vector<char>> before_;
};

void reserve_plan(Reservation& r, const VehicleSpec& v, const Samples& s) {
  r.model = v.model;
  r.poses = s.poses;
  r.holds_at_end = true;
  r.index();
}

// The priorities the failure of `record` teaches: its vehicle before the planned vehicles
// that blocked it most. False if none can be added (none blocked it, or each must precede
// it already).
bool learn(const OrderRecord& record, PartialOrder& priorities, std::vector<std::size_t>& order) {
  const std::size_t failed = record.failures.front().vehicle;
  long worst = 0;
  for (std::size_t j = 0; j < record.blocked.size(); ++j)
    if (record.blocker_planned[j]) worst = std::max(worst, record.blocked[j]);
  if (worst == 0) return false;
  bool learnt = false;
  // In the order they were planned, so that the earliest blocker ends up right after it.
  for (std::size_t j : record.order)
    if (record.blocker_planned[j] && record.blocked[j] > 0 &&
        static_cast<double>(record.blocked[j]) >= kBlockerShare * static_cast<double>(worst))
      learnt = priorities.put_before(failed, j, order) || learnt;
  return learnt;
}

}  // namespace

FleetOutcome plan_in_priority(const Scenario& scenario, const SearchParams& sp,
                              std::vector<std::size_t> order, std::size_t hold_samples,
                              const VehicleSearchFn& search) {
  const std::size_t count = scenario.vehicles.size();
  FleetOutcome out;
  PartialOrder priorities(count);
  std::vector<std::optional<Samples>> previous(count);  // plans of the previous order
  std::vector<std::size_t> previous_order;
  std::size_t previous_planned = 0;  // leading vehicles of the previous order with a plan
  std::vector<long> allowed(count, sp.max_expansions);  // each vehicle's budget per search
  for (int attempt = 0; attempt < sp.max_order_attempts; ++attempt) {
    const bool last = attempt + 1 == sp.max_order_attempts;
    OrderRecord record;
    record.order = order;
    std::vector<Reservation> reserved(count);  // by vehicle: its plan, or its start
    out.planned.assign(count, std::nullopt);
    // Phase 1: the leading vehicles of the previous order keep their plans (a plan depends
    // only on the vehicles before it and their plans).
    while (record.reused < previous_planned &&
           order[record.reused] == previous_order[record.reused])
      ++record.reused;
    for (std::size_t n = 0; n < record.reused; ++n) {
      const std::size_t i = order[n];
      out.planned[i] = previous[i];
      reserve_plan(reserved[i], scenario.vehicles[i], *out.planned[i]);
    }
    // Phase 2: the others in turn, against those before them.
    std::size_t first_failure = count;
    for (std::size_t n = record.reused; n < count; ++n) {
      const std::size_t i = order[n];
      // Vehicles not planned yet stand at their starts for hold_samples (their own search
      // then gets them away in time, or fails); those that failed stand there for ever.
      Reserved others;
      std::vector<std::size_t> owner;
      for (std::size_t j = 0; j < count; ++j) {
        if (j == i) continue;
        if (!out.planned[j]) {
          const bool failed = std::any_of(record.failures.begin(), record.failures.end(),
                                          [&](const VehicleFailure& f) { return f.vehicle == j; });
          Reservation& r = reserved[j];
          if (r.poses.empty() || r.holds_at_end != failed) {
            r.model = scenario.vehicles[j].model;
            r.poses.assign(failed ? 1 : hold_samples, scenario.vehicles[j].start);
            r.holds_at_end = failed;
            r.index();
          }
        }
        others.push_back(&reserved[j]);
        owner.push_back(j);
      }
      const long left = sp.max_total_expansions - out.expansions;
      if (left <= 0) {
        out.total_exhausted = true;
        record.failures.push_back({i, "not searched: the total budget was spent"});
        break;
      }
      const auto budget = static_cast<int>(std::min<long>(allowed[i], left));
      VehicleOutcome outcome = search(i, others, budget);
      out.expansions += outcome.expansions;
      if (!outcome.samples) {
        if (outcome.exhausted && budget < allowed[i]) out.total_exhausted = true;
        if (record.failures.empty()) {
          first_failure = n;
          record.blocked.assign(count, 0);
          record.blocker_planned.assign(count, false);
          record.parked.assign(count, 0);
          for (std::size_t e = 0; e < outcome.blocked.size() && e < owner.size(); ++e) {
            record.blocked[owner[e]] = outcome.blocked[e];
            record.parked[owner[e]] = outcome.parked[e];
            record.blocker_planned[owner[e]] = out.planned[owner[e]].has_value();
          }
        }
        record.failures.push_back({i, outcome.reason, outcome.exhausted});
        if (!last && !out.total_exhausted) break;
        if (out.total_exhausted) break;
        continue;
      }
      reserve_plan(reserved[i], scenario.vehicles[i], *outcome.samples);
      out.planned[i] = std::move(outcome.samples);
    }
    out.failures = record.failures;
    out.orders.push_back(record);
    if (out.failures.empty() || last || out.total_exhausted) break;
    // Phase 3: the next order, from what this failure teaches.
    previous = out.planned;
    previous_order = order;
    previous_planned = first_failure;
    if (learn(out.orders.back(), priorities, order)) continue;
    // Nothing to learn: no other vehicle stood in its way, so no order helps; a search that
    // ran out of budget tries once more, in the same order, with the boosted budget.
    const std::size_t failed = out.failures.front().vehicle;
    const std::vector<long>& blocked = out.orders.back().blocked;
    if (std::any_of(blocked.begin(), blocked.end(), [](long c) { return c > 0; }) ||
        !(sp.boost_expansions > allowed[failed]) || !out.failures.front().exhausted)
      break;
    allowed[failed] = sp.boost_expansions;
  }
  if (!out.failures.empty()) out.planned.assign(count, std::nullopt);
  return out;
}

}  // namespace fleetbed::search
