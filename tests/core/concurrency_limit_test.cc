// The one concurrency limiter (used by llm::LimitedProvider and eval's runner): never more
// than N holders, admission in FIFO order of arrival, 0 = unlimited, permits released on
// destruction and movable.
#include "core/concurrency_limit.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace ifl {
namespace {

// Polls `done` for up to 20 s (the machine may be loaded); true when it held.
template <typename Pred>
bool WaitFor(Pred done) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}

TEST(ConcurrencyLimit, NeverMoreThanTheLimitHoldAtOnce) {
  ConcurrencyLimit limit(3);
  std::atomic<int> inside{0}, peak{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 8; ++t) {
    threads.emplace_back([&] {
      for (int i = 0; i < 20; ++i) {
        const auto permit = limit.Acquire();
        const int now = ++inside;
        int seen = peak.load();
        while (now > seen && !peak.compare_exchange_weak(seen, now)) {
        }
        std::this_thread::sleep_for(std::chrono::microseconds(200));
        --inside;
      }
    });
  }
  for (auto& t : threads) t.join();
  EXPECT_LE(peak.load(), 3);
  EXPECT_EQ(limit.peak(), peak.load());
  EXPECT_GE(limit.peak(), 2);  // eight threads do overlap
  EXPECT_EQ(limit.waiting(), 0);
}

TEST(ConcurrencyLimit, AdmitsWaitersInOrderOfArrival) {
  ConcurrencyLimit limit(1);
  std::optional<ConcurrencyLimit::Permit> held(limit.Acquire());
  std::mutex mutex;
  std::vector<int> order;
  std::vector<std::thread> threads;
  for (int i = 0; i < 6; ++i) {
    // Each waiter arrives only after the previous one is queued.
    threads.emplace_back([&, i] {
      const auto permit = limit.Acquire();
      std::lock_guard lock(mutex);
      order.push_back(i);
    });
    ASSERT_TRUE(WaitFor([&] { return limit.waiting() == i + 1; }));
  }
  {
    std::lock_guard lock(mutex);
    EXPECT_TRUE(order.empty());  // all wait behind the held permit
  }
  held.reset();
  for (auto& t : threads) t.join();
  EXPECT_EQ(order, (std::vector<int>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(limit.peak(), 1);
}

TEST(ConcurrencyLimit, ALaterArrivalDoesNotOvertakeAnEarlierWaiter) {
  // Limit 2, both held: A queues first, B second. Releasing one slot must admit A, not B.
  ConcurrencyLimit limit(2);
  std::optional<ConcurrencyLimit::Permit> first(limit.Acquire());
  std::optional<ConcurrencyLimit::Permit> second(limit.Acquire());
  std::atomic<bool> a_in{false}, b_in{false}, a_leave{false};
  std::thread a([&] {
    const auto permit = limit.Acquire();
    a_in = true;
    ASSERT_TRUE(WaitFor([&] { return a_leave.load(); }));
  });
  ASSERT_TRUE(WaitFor([&] { return limit.waiting() == 1; }));
  std::thread b([&] {
    const auto permit = limit.Acquire();
    b_in = true;
  });
  ASSERT_TRUE(WaitFor([&] { return limit.waiting() == 2; }));
  first.reset();
  ASSERT_TRUE(WaitFor([&] { return a_in.load(); }));
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_FALSE(b_in.load());  // the two slots are A's and `second`
  second.reset();
  ASSERT_TRUE(WaitFor([&] { return b_in.load(); }));
  a_leave = true;
  a.join();
  b.join();
}

TEST(ConcurrencyLimit, AReleasingHolderCannotBargePastAWaiter) {
  // Without tickets the thread that just released usually wins the slot straight back
  // (the waiter still has to be woken and scheduled); in FIFO order the waiter goes first.
  ConcurrencyLimit limit(1);
  std::optional<ConcurrencyLimit::Permit> held(limit.Acquire());
  std::mutex mutex;
  std::vector<std::string> order;
  std::thread waiter([&] {
    const auto permit = limit.Acquire();
    std::lock_guard lock(mutex);
    order.push_back("waiter");
  });
  ASSERT_TRUE(WaitFor([&] { return limit.waiting() == 1; }));
  held.reset();
  {
    const auto again = limit.Acquire();
    std::lock_guard lock(mutex);
    order.push_back("releaser");
  }
  waiter.join();
  EXPECT_EQ(order, (std::vector<std::string>{"waiter", "releaser"}));
}

TEST(ConcurrencyLimit, ZeroIsUnlimited) {
  ConcurrencyLimit limit(0);
  std::vector<ConcurrencyLimit::Permit> permits;
  for (int i = 0; i < 50; ++i) permits.push_back(limit.Acquire());
  EXPECT_EQ(limit.peak(), 50);
  EXPECT_EQ(limit.limit(), 0);
}

TEST(ConcurrencyLimit, AMovedPermitReleasesOnce) {
  ConcurrencyLimit limit(1);
  {
    auto permit = limit.Acquire();
    ConcurrencyLimit::Permit moved(std::move(permit));
  }
  // Exactly one slot came back: one holder gets in (none leaked), a second must wait (the
  // moved-from permit released nothing).
  std::optional<ConcurrencyLimit::Permit> again(limit.Acquire());
  std::atomic<bool> entered{false};
  std::thread other([&] {
    const auto permit = limit.Acquire();
    entered = true;
  });
  ASSERT_TRUE(WaitFor([&] { return limit.waiting() == 1; }));
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_FALSE(entered.load());
  again.reset();
  other.join();
  EXPECT_TRUE(entered.load());
  EXPECT_EQ(limit.peak(), 1);
}

TEST(ConcurrencyLimitDeathTest, NegativeLimitIsABug) {
  EXPECT_DEATH(ConcurrencyLimit(-1), "concurrency limit");
}

}  // namespace
}  // namespace ifl
