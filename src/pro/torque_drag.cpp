#include "bhadyn/pro/torque_drag.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "bhadyn/model/error.hpp"
#include "bhadyn/model/threads.hpp"
#include "bhadyn/pro/statics.hpp"

namespace bhadyn::pro {

namespace {

constexpr std::array<DrillingOperation, 4> kOperations = {
    DrillingOperation::kRotatingOnBottom, DrillingOperation::kRotatingOffBottom,
    DrillingOperation::kPickUp, DrillingOperation::kSlackOff};

// The statics of one operation: the base options with its friction and bit load.
StaticsOptions operation_options(const StaticsOptions& base, DrillingOperation op) {
  StaticsOptions o = base;
  switch (op) {
    case DrillingOperation::kRotatingOnBottom:
      o.friction = FrictionMode::kRotating;
      break;
    case DrillingOperation::kRotatingOffBottom:
      o.friction = FrictionMode::kRotating;
      o.wob = 0.0;
      o.torque_on_bit = 0.0;
      break;
    case DrillingOperation::kPickUp:
      o.friction = FrictionMode::kHoisting;
      o.wob = 0.0;
      o.torque_on_bit = 0.0;
      break;
    case DrillingOperation::kSlackOff:
      o.friction = FrictionMode::kLowering;
      o.wob = 0.0;
      o.torque_on_bit = 0.0;
      break;
  }
  return o;
}

TorqueDragOperation summarise(DrillingOperation op, const StaticsOptions& o,
                              const StaticsResult& r) {
  TorqueDragOperation t;
  t.operation = op;
  t.friction = o.friction;
  t.wob = o.wob;
  t.torque_on_bit = o.torque_on_bit;
  t.report = r.report;
  t.newton_iterations = r.newton_iterations;
  if (!r.report.ok()) return t;
  t.hook_load = r.hook_load;
  t.surface_torque = r.top_torque;
  for (const StaticsContact& c : r.contacts) {
    if (c.where == "bit") continue;  // the bit's reaction is the bit side force, not a drag
    ++t.contact_nodes;
    const double f = std::hypot(c.force, c.friction_force);
    if (f > t.max_contact_force) {
      t.max_contact_force = f;
      t.max_contact_md = c.md;
    }
  }
  return t;
}

}  // namespace

std::string operation_name(DrillingOperation op) {
  switch (op) {
    case DrillingOperation::kRotatingOnBottom:
      return "rotating on bottom";
    case DrillingOperation::kRotatingOffBottom:
      return "rotating off bottom";
    case DrillingOperation::kPickUp:
      return "pick-up";
    case DrillingOperation::kSlackOff:
      return "slack-off";
  }
  return "?";
}

TorqueDragOptions TorqueDragOptions::from_study(const model::Study& study) {
  TorqueDragOptions o;
  o.statics = StaticsOptions::from_study(study);
  o.statics.model_length = -1.0;
  return o;
}

void TorqueDragOptions::validate() const {
  statics.validate();
  if (threads < 0 || threads > 4096) {
    throw InputError("threads", "must be 0 (every core) or a thread count up to 4096");
  }
}

const TorqueDragOperation* TorqueDragResult::find(DrillingOperation op) const {
  for (const TorqueDragOperation& t : operations) {
    if (t.operation == op) return &t;
  }
  return nullptr;
}

TorqueDragResult analyse_torque_drag(const model::Study& study, const TorqueDragOptions& options) {
  options.validate();
  TorqueDragResult result;
  result.options = options;
  result.bit_md = model::bit_depth(study);
  std::array<StaticsResult, kOperations.size()> statics;
  std::array<StaticsOptions, kOperations.size()> opts;
  for (std::size_t i = 0; i < kOperations.size(); ++i)
    opts[i] = operation_options(options.statics, kOperations[i]);
  // Each task writes its own slot: the same result whatever the thread count.
  model::parallel_for(static_cast<int>(kOperations.size()), options.threads, [&](int i) {
    statics[static_cast<std::size_t>(i)] =
        analyse_statics(study, opts[static_cast<std::size_t>(i)]);
  });
  double elapsed = 0.0;
  for (std::size_t i = 0; i < kOperations.size(); ++i) {
    result.operations.push_back(summarise(kOperations[i], opts[i], statics[i]));
    elapsed += statics[i].report.elapsed_seconds;
    if (statics[i].report.ok() && !statics[i].nodes.empty()) {
      double top = statics[i].nodes.front().md;
      for (const StaticsNode& n : statics[i].nodes)
        top = std::min(top, n.md);
      result.model_top_md = top;
    }
  }
  result.report.elapsed_seconds = elapsed;
  for (const TorqueDragOperation& t : result.operations) {
    if (!t.report.ok()) {
      result.report.status = t.report.status;
      result.report.last_residual = t.report.last_residual;
      result.report.message = operation_name(t.operation) + ": " + t.report.message;
      return result;
    }
  }
  result.report.message = "4 statics to the model top converged";
  return result;
}

}  // namespace bhadyn::pro
