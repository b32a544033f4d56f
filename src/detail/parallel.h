#pragma once

#include <atomic>
#include <exception>

namespace reliefseg::detail {

/// Carries an exception out of an OpenMP region, which none may leave (it would end the
/// process in std::terminate): run each iteration's body, and each thread's set-up, through
/// `run`, and call `rethrow` after the region. The first exception is kept; once one is
/// thrown the bodies still to run are skipped, so a failed loop ends early.
///
///     detail::ParallelErrors errors;
///     #pragma omp parallel for
///     for (std::int64_t i = 0; i < n; ++i) errors.run([&] { out[i] = work(i); });
///     errors.rethrow();
class ParallelErrors {
 public:
  template <typename Body>
  void run(const Body& body) noexcept {
    if (failed_.load(std::memory_order_relaxed)) return;
    try {
      body();
    } catch (...) {
      keep(std::current_exception());
    }
  }

  /// Throws the kept exception, if any (after the region, on one thread).
  void rethrow() const {
    if (failure_) std::rethrow_exception(failure_);
  }

 private:
  void keep(std::exception_ptr e) noexcept {
#pragma omp critical(reliefseg_parallel_errors)
    if (!failure_) failure_ = std::move(e);
    failed_.store(true, std::memory_order_relaxed);
  }

  std::atomic<bool> failed_{false};
  std::exception_ptr failure_;
};

}  // namespace reliefseg::detail
