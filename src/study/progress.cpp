#include "bhadyn/study/progress.hpp"

#include <algorithm>

namespace bhadyn::study {

void Progress::set(double fraction, std::string stage) {
  const double from = from_.load();
  fraction_.store(from + std::clamp(fraction, 0.0, 1.0) * (to_.load() - from));
  std::lock_guard lock(mutex_);
  stage_ = std::move(stage);
}

void Progress::set_range(double from, double to) {
  from_.store(std::clamp(from, 0.0, 1.0));
  to_.store(std::clamp(to, from_.load(), 1.0));
}

std::string Progress::stage() const {
  std::lock_guard lock(mutex_);
  return stage_;
}

}  // namespace bhadyn::study
