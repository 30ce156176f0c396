// The error every fit throws when it has too few points to give a meaningful answer.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace rainslide::stats {

// Thrown instead of returning a number that the data cannot support. `given` and `needed` count
// whatever the fit consumes (samples, non-empty bins, distinct values, aftershocks), named by
// `unit` in the message, e.g. "power-law MLE: 7 tail samples given, at least 10 needed".
class InsufficientData : public std::runtime_error {
 public:
  InsufficientData(const std::string& fit, std::size_t given, std::size_t needed,
                   const std::string& unit);

  std::size_t given() const noexcept { return given_; }
  std::size_t needed() const noexcept { return needed_; }

 private:
  std::size_t given_;
  std::size_t needed_;
};

}  // namespace rainslide::stats
