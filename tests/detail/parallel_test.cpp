#include "detail/parallel.h"

#include <gtest/gtest.h>

#include <atomic>
#include <new>
#include <vector>

#include "reliefseg/core/errors.h"

namespace reliefseg::detail {
namespace {

TEST(ParallelErrors, CarriesTheExceptionOfOneIterationOutOfTheRegion) {
  ParallelErrors errors;
  std::vector<int> done(1000, 0);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < 1000; ++i) {
    errors.run([&] {
      if (i == 617) throw InvalidInput("iteration 617");
      done[std::size_t(i)] = 1;
    });
  }
  try {
    errors.rethrow();
    FAIL() << "no exception";
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "iteration 617");
  }
  EXPECT_EQ(done[617], 0);
}

TEST(ParallelErrors, KeepsTheTypeOfAnAllocationFailure) {
  ParallelErrors errors;
#pragma omp parallel
  {
    errors.run([] { throw std::bad_alloc(); });
  }
  EXPECT_THROW(errors.rethrow(), std::bad_alloc);
}

TEST(ParallelErrors, SkipsTheBodiesLeftOnceOneThrew) {
  ParallelErrors errors;
  std::atomic<int> ran = 0;
#pragma omp parallel for schedule(static) num_threads(1)
  for (int i = 0; i < 100; ++i) {
    errors.run([&] {
      ++ran;
      if (i == 3) throw InvalidInput("iteration 3");
    });
  }
  EXPECT_EQ(ran, 4);
  EXPECT_THROW(errors.rethrow(), InvalidInput);
}

TEST(ParallelErrors, RunsEveryBodyAndRethrowsNothingWithoutAnException) {
  ParallelErrors errors;
  std::atomic<int> ran = 0;
#pragma omp parallel for
  for (int i = 0; i < 100; ++i) errors.run([&] { ++ran; });
  EXPECT_NO_THROW(errors.rethrow());
  EXPECT_EQ(ran, 100);
}

}  // namespace
}  // namespace reliefseg::detail
