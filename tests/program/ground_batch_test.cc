// The host's decoding of the worker's flat `ground` answers (program/ground_batch.h): what a
// well-formed answer holds comes back exactly, and any malformed answer (cut short, wrong
// counts, impossible sizes, unknown tags, non-finite numbers, trailing bytes, random damage)
// is an error, never a crash or a huge allocation.
#include "program/ground_batch.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/rng.h"

namespace ifl::program {
namespace {

void Number(flat::Writer& w, double d) {
  w.U8(static_cast<std::uint8_t>(flat::Tag::kNumber));
  w.F64(d);
}

// Two answers: a plan (pick with three numbers, place with a string and a pose) and a
// failure with printed output.
std::string WellFormed() {
  flat::Writer w;
  w.U32(flat::kResponseMagic);
  w.U32(2);
  w.U8(static_cast<std::uint8_t>(flat::Status::kPlan));
  w.U32(2);
  w.Str("pick");
  w.U32(3);
  Number(w, 0.1);
  Number(w, -0.5);
  Number(w, 0.02);
  w.Str("place");
  w.U32(2);
  w.U8(static_cast<std::uint8_t>(flat::Tag::kString));
  w.Str("object_4");
  w.U8(static_cast<std::uint8_t>(flat::Tag::kPose));
  for (double v : {0.1, -0.4, 0.02, 0.0, 0.0, 0.5}) w.F64(v);
  w.U8(static_cast<std::uint8_t>(flat::Status::kError));
  w.Str("exception");
  w.Str("ZeroDivisionError: division by zero");
  w.Str("Traceback ...\nZeroDivisionError: division by zero");
  w.I32(3);
  w.Str("hello");
  return w.Take();
}

TEST(GroundBatchCodec, AWellFormedAnswerDecodesToPlansAndErrors) {
  auto decoded = DecodeGroundResponse(WellFormed(), 2);
  ASSERT_TRUE(decoded.has_value()) << decoded.error();
  ASSERT_EQ(decoded->size(), 2u);
  const auto& plan = (*decoded)[0];
  ASSERT_TRUE(plan.has_value());
  ASSERT_EQ(plan->size(), 2u);
  EXPECT_EQ((*plan)[0], (Action{"pick", {0.1, -0.5, 0.02}}));
  EXPECT_EQ((*plan)[1].params[0], ActionParam(std::string("object_4")));
  const Pose& pose = std::get<Pose>((*plan)[1].params[1]);
  EXPECT_NEAR(pose.position.y(), -0.4, 1e-12);
  EXPECT_NEAR(pose.Euler()[2], 0.5, 1e-12);
  const auto& failed = (*decoded)[1];
  ASSERT_FALSE(failed.has_value());
  EXPECT_EQ(failed.error().kind, ProgramErrorKind::kException);
  EXPECT_EQ(failed.error().line, 3);
  EXPECT_EQ(failed.error().message, "ZeroDivisionError: division by zero");
  EXPECT_NE(failed.error().traceback.find("The program printed:\nhello"), std::string::npos);
}

TEST(GroundBatchCodec, TheRequestHoldsIndicesSeedsAndTypedParameters) {
  const std::vector<ParameterVector> params = {
      {0.25, std::string("a")}, {-1.0, std::string("b")}, {2.0, std::string("object_7")}};
  const std::vector<std::uint64_t> seeds = {11, 12, 13};
  const std::vector<std::size_t> indices = {0, 2};
  flat::Writer w;
  EncodeGroundRequest(indices, params, seeds, 2, w);
  flat::Reader r(w.data());
  std::uint32_t magic = 0, count = 0, arity = 0;
  ASSERT_TRUE(r.U32(magic) && r.U32(count) && r.U32(arity));
  EXPECT_EQ(magic, flat::kRequestMagic);
  EXPECT_EQ(count, 2u);
  EXPECT_EQ(arity, 2u);
  for (const std::size_t i : indices) {
    std::uint64_t index = 0, seed = 0;
    std::uint8_t tag = 0;
    double d = 0;
    std::string_view s;
    ASSERT_TRUE(r.U64(index) && r.U64(seed) && r.U8(tag) && r.F64(d));
    EXPECT_EQ(index, i);
    EXPECT_EQ(seed, seeds[i]);
    EXPECT_EQ(tag, static_cast<std::uint8_t>(flat::Tag::kNumber));
    EXPECT_EQ(d, std::get<double>(params[i][0]));
    ASSERT_TRUE(r.U8(tag) && r.Str(s));
    EXPECT_EQ(tag, static_cast<std::uint8_t>(flat::Tag::kString));
    EXPECT_EQ(s, std::get<std::string>(params[i][1]));
  }
  EXPECT_TRUE(r.done());
}

TEST(GroundBatchCodec, EveryTruncationIsMalformed) {
  const std::string full = WellFormed();
  for (std::size_t n = 0; n < full.size(); ++n) {
    EXPECT_FALSE(DecodeGroundResponse(std::string_view(full).substr(0, n), 2).has_value()) << n;
  }
  EXPECT_FALSE(DecodeGroundResponse(full + "x", 2).has_value());  // trailing bytes
  EXPECT_FALSE(DecodeGroundResponse(full, 1).has_value());        // answers for other calls
  EXPECT_FALSE(DecodeGroundResponse(full, 3).has_value());
}

TEST(GroundBatchCodec, ImpossibleSizesTagsAndNumbersAreMalformed) {
  const auto with = [](auto&& body) {
    flat::Writer w;
    w.U32(flat::kResponseMagic);
    w.U32(1);
    body(w);
    return DecodeGroundResponse(w.data(), 1);
  };
  // 4 billion actions in a few bytes: refused before anything is reserved.
  EXPECT_FALSE(with([](flat::Writer& w) {
                 w.U8(0);
                 w.U32(std::numeric_limits<std::uint32_t>::max());
               }).has_value());
  EXPECT_FALSE(with([](flat::Writer& w) {
                 w.U8(0);
                 w.U32(1);
                 w.Str("pick");
                 w.U32(std::numeric_limits<std::uint32_t>::max());
               }).has_value());
  // A name longer than the answer.
  EXPECT_FALSE(with([](flat::Writer& w) {
                 w.U8(0);
                 w.U32(1);
                 w.U32(1000);
               }).has_value());
  EXPECT_FALSE(with([](flat::Writer& w) { w.U8(7); }).has_value());  // unknown status
  for (const double bad : {std::nan(""), std::numeric_limits<double>::infinity()}) {
    EXPECT_FALSE(with([bad](flat::Writer& w) {
                   w.U8(0);
                   w.U32(1);
                   w.Str("pick");
                   w.U32(1);
                   Number(w, bad);
                 }).has_value());
  }
  EXPECT_FALSE(with([](flat::Writer& w) {
                 w.U8(0);
                 w.U32(1);
                 w.Str("pick");
                 w.U32(1);
                 w.U8(9);  // unknown parameter tag
                 w.F64(1.0);
               }).has_value());
  EXPECT_TRUE(with([](flat::Writer& w) {
                w.U8(0);
                w.U32(0);  // an empty plan is an answer (CCSP counts it as a failure mode)
              }).has_value());
}

TEST(GroundBatchCodec, RandomDamageNeverCrashes) {
  const std::string full = WellFormed();
  Rng rng(5);
  int decoded = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    std::string damaged = full;
    const int flips = 1 + static_cast<int>(rng.UniformInt(4));
    for (int f = 0; f < flips; ++f) {
      damaged[rng.UniformInt(damaged.size())] = static_cast<char>(rng.UniformInt(256));
    }
    auto r = DecodeGroundResponse(damaged, 2);
    if (r) {
      ++decoded;
      EXPECT_EQ(r->size(), 2u);
    }
  }
  // Damage inside numbers or strings still decodes; damage to sizes and tags does not.
  EXPECT_GT(decoded, 0);
  EXPECT_LT(decoded, 4000);
}

}  // namespace
}  // namespace ifl::program
