#include "playmaker/core/background_worker.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <future>
#include <vector>

namespace playmaker {
namespace {

TEST(BackgroundWorker, RunsJobsInOrderOffTheCallersThread) {
  std::vector<int> order;
  std::thread::id where;
  {
    BackgroundWorker worker(4);
    for (int i = 0; i < 4; ++i)
      EXPECT_TRUE(worker.post([&order, &where, i] {
        order.push_back(i);
        where = std::this_thread::get_id();
      }));
    EXPECT_TRUE(worker.drain(5.0));
    EXPECT_EQ(worker.done(), 4u);
  }
  EXPECT_EQ(order, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_NE(where, std::this_thread::get_id());
}

TEST(BackgroundWorker, AFullQueueRefusesWithoutWaiting) {
  std::atomic<bool> release{false};
  std::atomic<bool> started{false};
  BackgroundWorker worker(2);
  ASSERT_TRUE(worker.post([&] {
    started = true;
    while (!release) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }));
  // Once the stalled job runs, nothing leaves the queue: the two that fit are its whole room.
  while (!started) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  int posted = 0;
  while (worker.post([] {})) ++posted;
  EXPECT_EQ(posted, 2);
  // A post that waited for room would wait for the stalled job, which only this thread releases:
  // it would never return. Not a timing bound (those flake on a loaded machine): 5 s is "never".
  auto refused = std::async(std::launch::async, [&] { return worker.post([] {}); });
  if (refused.wait_for(std::chrono::seconds(5)) != std::future_status::ready) {
    release = true;  // let it finish, then fail
    FAIL() << "post() on a full queue waited for the running job";
  }
  EXPECT_FALSE(refused.get());
  EXPECT_GE(worker.refused(), 2u);
  EXPECT_TRUE(worker.busy());
  EXPECT_FALSE(worker.drain(0.02)) << "a stalled job: the drain gives up in its budget";
  release = true;
  EXPECT_TRUE(worker.drain(5.0));
  EXPECT_FALSE(worker.busy());
}

TEST(BackgroundWorker, AThrowingJobDoesNotStopTheThread) {
  BackgroundWorker worker(4);
  int ran = 0;
  ASSERT_TRUE(worker.post([] { throw std::runtime_error("disk on fire"); }));
  ASSERT_TRUE(worker.post([&ran] { ++ran; }));
  EXPECT_TRUE(worker.drain(5.0));
  EXPECT_EQ(ran, 1);
}

}  // namespace
}  // namespace playmaker
