#include "program/ground_batch.h"

#include <fmt/format.h>

#include <cmath>
#include <utility>

#include "core/check.h"

namespace ifl::program {

namespace {

using Malformed = std::unexpected<std::string>;

void EncodeParam(const ActionParam& p, flat::Writer& out) {
  if (const double* d = std::get_if<double>(&p)) {
    out.U8(static_cast<std::uint8_t>(flat::Tag::kNumber));
    out.F64(*d);
  } else if (const std::string* s = std::get_if<std::string>(&p)) {
    out.U8(static_cast<std::uint8_t>(flat::Tag::kString));
    out.Str(*s);
  } else {
    const Pose& pose = std::get<Pose>(p);
    const auto rpy = pose.Euler();
    out.U8(static_cast<std::uint8_t>(flat::Tag::kPose));
    for (double v :
         {pose.position.x(), pose.position.y(), pose.position.z(), rpy[0], rpy[1], rpy[2]}) {
      out.F64(v);
    }
  }
}

// One parameter; false when the bytes are not one.
bool DecodeParam(flat::Reader& in, std::vector<ActionParam>& params) {
  std::uint8_t tag = 0;
  if (!in.U8(tag)) return false;
  switch (static_cast<flat::Tag>(tag)) {
    case flat::Tag::kNumber: {
      double d = 0;
      if (!in.F64(d) || !std::isfinite(d)) return false;
      params.emplace_back(d);
      return true;
    }
    case flat::Tag::kString: {
      std::string_view s;
      if (!in.Str(s)) return false;
      params.emplace_back(std::string(s));
      return true;
    }
    case flat::Tag::kPose: {
      double v[6];
      for (double& x : v) {
        if (!in.F64(x) || !std::isfinite(x)) return false;
      }
      params.emplace_back(Pose::FromXyzRpy(v[0], v[1], v[2], v[3], v[4], v[5]));
      return true;
    }
  }
  return false;
}

}  // namespace

void EncodeGroundRequest(std::span<const std::size_t> indices,
                         const std::vector<ParameterVector>& params,
                         const std::vector<std::uint64_t>& seeds, std::size_t arity,
                         flat::Writer& out) {
  out.U32(flat::kRequestMagic);
  out.U32(static_cast<std::uint32_t>(indices.size()));
  out.U32(static_cast<std::uint32_t>(arity));
  for (const std::size_t i : indices) {
    IFL_CHECK(params[i].size() == arity, "call {} has {} parameters, not {}", i, params[i].size(),
              arity);
    out.U64(i);
    out.U64(seeds[i]);
    for (const ActionParam& p : params[i]) EncodeParam(p, out);
  }
}

std::expected<std::vector<std::expected<Plan, ProgramError>>, std::string> DecodeGroundResponse(
    std::string_view payload, std::size_t count) {
  flat::Reader in(payload);
  std::uint32_t magic = 0;
  std::uint32_t n = 0;
  if (!in.U32(magic) || magic != flat::kResponseMagic) return Malformed("no response header");
  if (!in.U32(n) || n != count) {
    return Malformed(fmt::format("{} answers to {} calls", n, count));
  }
  std::vector<std::expected<Plan, ProgramError>> out;
  out.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    const auto bad = [i](std::string_view what) {
      return Malformed(fmt::format("answer {}: {}", i, what));
    };
    std::uint8_t status = 0;
    if (!in.U8(status)) return bad("cut short");
    if (status == static_cast<std::uint8_t>(flat::Status::kPlan)) {
      std::uint32_t actions = 0;
      if (!in.U32(actions) || actions > in.remaining() / flat::kMinActionBytes) {
        return bad("bad action count");
      }
      Plan plan;
      plan.reserve(actions);
      for (std::uint32_t a = 0; a < actions; ++a) {
        std::string_view name;
        std::uint32_t params = 0;
        if (!in.Str(name) || !in.U32(params) || params > in.remaining() / flat::kMinParamBytes) {
          return bad("bad action");
        }
        Action& action = plan.emplace_back(Action{std::string(name), {}});
        action.params.reserve(params);
        for (std::uint32_t k = 0; k < params; ++k) {
          if (!DecodeParam(in, action.params)) return bad("bad parameter");
        }
      }
      out.emplace_back(std::move(plan));
    } else if (status == static_cast<std::uint8_t>(flat::Status::kError)) {
      std::string_view kind, message, traceback, printed;
      std::int32_t line = 0;
      if (!in.Str(kind) || !in.Str(message) || !in.Str(traceback) || !in.I32(line) ||
          !in.Str(printed)) {
        return bad("bad error");
      }
      ProgramError e{ProgramErrorKindFromString(kind), std::string(message), std::string(traceback),
                     std::max(0, line)};
      // The printed text goes first: the last line of the text is the failure's headline
      // (ccsp::ErrorSummaryLine), which must be the exception, not a line the program printed.
      if (!printed.empty()) {
        e.traceback = "The program printed:\n" + std::string(printed) +
                      (printed.ends_with('\n') ? "" : "\n") + e.FeedbackText();
      }
      out.emplace_back(std::unexpected(std::move(e)));
    } else {
      return bad("unknown status");
    }
  }
  if (!in.done()) return Malformed(fmt::format("{} bytes after the last answer", in.remaining()));
  return out;
}

}  // namespace ifl::program
