// Cancelled background jobs kept until they are done, not waited for.
#include <catch2/catch.hpp>

#include <memory>

#include "ui/cancelled_jobs.h"

using namespace gc;

namespace {

struct FakeJob {
  bool cancelled = false;
  bool finished = false;
  void cancel() { cancelled = true; }
  bool done() const { return finished; }
};

}  // namespace

TEST_CASE("cancelled jobs are cancelled, kept while they run, dropped once done", "[ui][jobs]") {
  CancelledJobs<FakeJob> jobs;
  jobs.add(nullptr);
  CHECK(jobs.size() == 0);
  auto running = std::make_unique<FakeJob>();
  FakeJob* runningJob = running.get();
  auto finished = std::make_unique<FakeJob>();
  finished->finished = true;
  jobs.add(std::move(running));
  jobs.add(std::move(finished));  // already done: not kept
  CHECK(runningJob->cancelled);
  CHECK(jobs.size() == 1);
  jobs.dropFinished();
  CHECK(jobs.size() == 1);  // still running
  runningJob->finished = true;
  jobs.dropFinished();
  CHECK(jobs.size() == 0);
}
