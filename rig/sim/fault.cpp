#include "rig/sim/fault.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <initializer_list>
#include <set>
#include <vector>

namespace jointd::rig {

std::string_view to_string(FaultKind k) {
  switch (k) {
    case FaultKind::kDriveFault:
      return "drive_fault";
    case FaultKind::kSilent:
      return "silent";
    case FaultKind::kFrameLoss:
      return "frame_loss";
    case FaultKind::kFrameDelay:
      return "frame_delay";
    case FaultKind::kBusOff:
      return "bus_off";
    case FaultKind::kEncoderJump:
      return "encoder_jump";
    case FaultKind::kLockedRotor:
      return "locked_rotor";
    case FaultKind::kValveSaturation:
      return "valve_saturation";
    case FaultKind::kReboot:
      return "reboot";
    case FaultKind::kSupplyLoss:
      return "supply_loss";
    case FaultKind::kValveStuck:
      return "valve_stuck";
    case FaultKind::kTransducerFailure:
      return "transducer_failure";
  }
  return "?";
}

namespace {
// Non-finite values parse too (as inf/nan) so the range check below names them.
bool parse_number(std::string_view s, double* out) {
  if (s.empty()) return false;
  std::string tmp(s);
  char* end = nullptr;
  const double v = std::strtod(tmp.c_str(), &end);
  if (end != tmp.c_str() + tmp.size()) return false;
  *out = v;
  return true;
}
enum class IntParse { kOk, kNotInteger, kTooLarge };
IntParse parse_integer(std::string_view s, std::int64_t* out) {
  if (s.empty()) return IntParse::kNotInteger;
  bool neg = false;
  if (s[0] == '-' || s[0] == '+') {
    neg = s[0] == '-';
    s.remove_prefix(1);
  }
  int base = 10;
  if (s.size() > 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X')) {
    base = 16;
    s.remove_prefix(2);
  }
  std::int64_t v = 0;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v, base);
  if (p != s.data() + s.size() || p == s.data()) return IntParse::kNotInteger;
  if (ec == std::errc::result_out_of_range) return IntParse::kTooLarge;
  if (ec != std::errc()) return IntParse::kNotInteger;
  *out = neg ? -v : v;
  return IntParse::kOk;
}
// Concatenation without operator+ chains (GCC 12 -Wrestrict false positives on them).
std::string cat(std::initializer_list<std::string_view> parts) {
  std::string out;
  for (std::string_view p : parts) out.append(p);
  return out;
}
}  // namespace

std::optional<FaultSpec> parse_fault(std::string_view text, std::string* error) {
  auto fail = [&](const std::string& why) -> std::optional<FaultSpec> {
    if (error) *error = cat({"--fault ", text, ": ", why});
    return std::nullopt;
  };
  std::vector<std::string_view> parts;
  for (std::size_t start = 0;;) {
    const std::size_t colon = text.find(':', start);
    parts.push_back(text.substr(start, colon == std::string_view::npos ? colon : colon - start));
    if (colon == std::string_view::npos) break;
    start = colon + 1;
  }
  FaultSpec f;
  f.text = std::string(text);
  const std::string_view kinds[] = {"drive_fault",  "silent",           "frame_loss",
                                    "frame_delay",  "bus_off",          "encoder_jump",
                                    "locked_rotor", "valve_saturation", "reboot",
                                    "supply_loss",  "valve_stuck",      "transducer_failure"};
  bool known = false;
  for (int i = 0; i < 12; ++i)
    if (parts[0] == kinds[i]) {
      f.kind = static_cast<FaultKind>(i);
      known = true;
    }
  if (!known)
    return fail(cat({"unknown fault '", parts[0],
                     "' (expected drive_fault, silent, frame_loss, frame_delay, bus_off, "
                     "encoder_jump, locked_rotor, valve_saturation, reboot, supply_loss, "
                     "valve_stuck or transducer_failure)"}));
  // Which keys each kind takes (besides t and for), and which it needs.
  std::set<std::string> allowed = {"t", "for"}, required;
  switch (f.kind) {
    case FaultKind::kDriveFault:
      allowed.insert({"node", "code"});
      required = {"node"};
      break;
    case FaultKind::kSilent:
    case FaultKind::kLockedRotor:
    case FaultKind::kValveSaturation:
    case FaultKind::kReboot:
    case FaultKind::kSupplyLoss:
    case FaultKind::kValveStuck:
    case FaultKind::kTransducerFailure:
      allowed.insert("node");
      required = {"node"};
      break;
    case FaultKind::kFrameLoss:
      allowed.insert("p");
      required = {"p"};
      break;
    case FaultKind::kFrameDelay:
      allowed.insert("ms");
      required = {"ms"};
      break;
    case FaultKind::kBusOff:
      break;
    case FaultKind::kEncoderJump:
      allowed.insert({"node", "counts"});
      required = {"node", "counts"};
      break;
  }
  std::set<std::string> seen;
  for (std::size_t i = 1; i < parts.size(); ++i) {
    const std::string_view kv = parts[i];
    const std::size_t eq = kv.find('=');
    if (eq == std::string_view::npos || eq == 0) return fail(cat({"'", kv, "' is not key=value"}));
    const std::string key(kv.substr(0, eq));
    const std::string_view value = kv.substr(eq + 1);
    if (!allowed.count(key)) {
      std::string list;
      for (const auto& a : allowed) {
        if (!list.empty()) list.append(", ");
        list.append(a);
      }
      return fail(cat({to_string(f.kind), " takes no key '", key, "' (keys: ", list, ")"}));
    }
    if (!seen.insert(key).second) return fail(cat({"key '", key, "' given twice"}));
    // Each key's accepted range; out-of-range values are refused, never clamped.
    const auto out_of_range = [&](std::string_view range) {
      return fail(cat({key, " must be in ", range, ", got ", value}));
    };
    if (key == "t" || key == "for" || key == "p" || key == "ms") {
      double d = 0;
      if (!parse_number(value, &d)) return fail(cat({key, "=", value, " is not a number"}));
      if (key == "t" || key == "for") {
        if (!(d >= 0 && d <= kMaxFaultTimeS)) return out_of_range("[0, 86400] s");
        (key == "t" ? f.t : f.duration) = d;
      } else if (key == "p") {
        if (!(d >= 0 && d <= 1)) return out_of_range("[0, 1] (a probability)");
        f.probability = d;
      } else {
        if (!(d > 0 && d <= kMaxFrameDelayMs)) return out_of_range("(0, 1000]");
        f.delay_ms = d;
      }
      continue;
    }
    std::int64_t n = 0;
    const IntParse r = parse_integer(value, &n);
    if (r == IntParse::kNotInteger) return fail(cat({key, "=", value, " is not an integer"}));
    const bool big = r == IntParse::kTooLarge;
    if (key == "node") {
      if (big || n < 1 || n > 127) return out_of_range("[1, 127]");
      f.node = static_cast<std::uint8_t>(n);
    } else if (key == "code") {
      if (big || n < 1 || n > 0xFFFF)
        return out_of_range("[0x0001, 0xFFFF] (a 16-bit EMCY error code; 0x0000 means no error)");
      f.code = static_cast<std::uint16_t>(n);
    } else {
      // 0x6064 is INTEGER32: a jump beyond it would wrap the reading, a jump of 0 is no fault.
      if (big || n == 0 || n < -kMaxEncoderJump || n > kMaxEncoderJump)
        return out_of_range("[-2147483647, 2147483647] and not 0");
      f.counts = n;
    }
  }
  for (const auto& r : required)
    if (!seen.count(r)) return fail(cat({to_string(f.kind), " needs ", r, "="}));
  // A reboot is over once the node has power again: off for `for` seconds, at once by default.
  if (f.kind == FaultKind::kReboot && f.duration < 0) f.duration = 0;
  return f;
}

}  // namespace jointd::rig
