// softmotion CLI — one JSON line → one problem (the parsing layer).
#include "problem_json.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <map>
#include <utility>

#include "softmotion/core/result.hpp"
#include "softmotion/core/tolerance.hpp"

namespace softmotion::cli {

namespace {

// ---------------------------------------------------------------------------
// JSON numbers that overflow a double.
//
// JSON can carry 1e400; nlohmann refuses it with out_of_range.406 and stops,
// which would lose both the field name and the id. We locate each overflowing
// number with a SAX pass, replace its token by `null`, parse again, and report
// error_not_finite on the field the number belonged to. (An overflowing number
// inside an unknown key is thereby ignored like the key; one inside `id` is
// echoed as null.)
// ---------------------------------------------------------------------------

/// Path of each overflowing number ("max_jerk[0]", "minimum_duration") → its text.
using Overflows = std::map<std::string, std::string>;

/// SAX handler that only tracks where in the document the parser is, so that
/// a parse error can be attributed to a path.
class PathTracker final : public nlohmann::json_sax<Json> {
 public:
  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override {
    frames_.push_back(Frame{false, 0, {}});
    return true;
  }
  bool key(string_t& k) override {
    frames_.back().key = k;
    return true;
  }
  bool end_object() override {
    frames_.pop_back();
    return value();
  }
  bool start_array(std::size_t) override {
    frames_.push_back(Frame{true, 0, {}});
    return true;
  }
  bool end_array() override {
    frames_.pop_back();
    return value();
  }
  bool parse_error(std::size_t position, const std::string& last_token,
                   const nlohmann::detail::exception& ex) override {
    error_id_ = ex.id;
    end_ = position;
    token_ = last_token;
    return false;
  }

  /// "max_jerk[0]" for the value being parsed now (keys of the top-level
  /// object bare, deeper keys after a dot, array indices in brackets).
  [[nodiscard]] std::string path() const {
    std::string p;
    for (std::size_t i = 0; i < frames_.size(); ++i) {
      const Frame& f = frames_[i];
      if (f.is_array) {
        p += "[" + std::to_string(f.index) + "]";
      } else {
        p += (i == 0 ? "" : ".") + f.key;
      }
    }
    return p;
  }
  [[nodiscard]] int error_id() const noexcept { return error_id_; }
  /// Byte offset one past the offending token (nlohmann's chars_read_total).
  [[nodiscard]] std::size_t token_end() const noexcept { return end_; }
  [[nodiscard]] const std::string& token() const noexcept { return token_; }

 private:
  struct Frame {
    bool is_array;
    std::size_t index;  // elements of an array seen so far
    std::string key;    // current key of an object
  };

  bool value() {
    if (!frames_.empty() && frames_.back().is_array) ++frames_.back().index;
    return true;
  }

  std::vector<Frame> frames_;
  int error_id_ = 0;
  std::size_t end_ = 0;
  std::string token_;
};

constexpr int kNumberOverflow = 406;  // nlohmann out_of_range.406

/// Parse `line` into `dom`, recording overflowing numbers (as null) in
/// `overflows`. False with `error` set on a syntax error.
bool parse_dom(const std::string& line, Json& dom, Overflows& overflows, CliError& error) {
  std::string text = line;
  // Each pass removes one overflowing token; a line cannot have more tokens than bytes.
  for (std::size_t pass = 0; pass <= line.size(); ++pass) {
    try {
      dom = Json::parse(text);
      return true;
    } catch (const Json::out_of_range& e) {
      if (e.id != kNumberOverflow) {
        error = CliError{kErrorParse, std::string("the line is not valid JSON: ") + e.what()};
        return false;
      }
      PathTracker tracker;
      (void)Json::sax_parse(text, &tracker);
      const std::string& token = tracker.token();
      const std::size_t end = tracker.token_end();
      if (tracker.error_id() != kNumberOverflow || end < token.size() ||
          text.compare(end - token.size(), token.size(), token) != 0) {
        // Cannot happen with nlohmann 3.x; keep a meaningful message anyway.
        error = CliError{to_string(Result::ErrorNotFinite),
                         std::string("a number does not fit in a double: ") + e.what()};
        return false;
      }
      overflows.emplace(tracker.path(), token);
      text.replace(end - token.size(), token.size(), "null");
    } catch (const Json::exception& e) {
      error = CliError{kErrorParse, std::string("the line is not valid JSON: ") + e.what()};
      return false;
    }
  }
  error = CliError{kErrorParse, "the line is not valid JSON"};
  return false;
}

// ---------------------------------------------------------------------------
// Fields.
// ---------------------------------------------------------------------------

enum class Need { Required, RequiredForPosition, Optional };

struct FieldSpec {
  Field field;  // its name comes from softmotion::field_name(), spelled once for library and CLI
  std::vector<double> CliProblem::*member;
  Need need;
};

// Canonical order: errors are looked for in this order, so a line with several
// faults always reports the same one.
const FieldSpec kAxisFields[] = {
    {Field::CurrentPosition, &CliProblem::current_position, Need::Required},
    {Field::CurrentVelocity, &CliProblem::current_velocity, Need::Optional},
    {Field::CurrentAcceleration, &CliProblem::current_acceleration, Need::Optional},
    {Field::TargetPosition, &CliProblem::target_position, Need::RequiredForPosition},
    {Field::TargetVelocity, &CliProblem::target_velocity, Need::Optional},
    {Field::TargetAcceleration, &CliProblem::target_acceleration, Need::Optional},
    {Field::MaxVelocity, &CliProblem::max_velocity, Need::Required},
    {Field::MinVelocity, &CliProblem::min_velocity, Need::Optional},
    {Field::MaxAcceleration, &CliProblem::max_acceleration, Need::Required},
    {Field::MinAcceleration, &CliProblem::min_acceleration, Need::Optional},
    {Field::MaxJerk, &CliProblem::max_jerk, Need::Required},
};

std::string indexed(const char* name, std::size_t i) { return std::string(name) + "[" + std::to_string(i) + "]"; }

std::string entries(std::size_t n) { return std::to_string(n) + (n == 1 ? " entry" : " entries"); }

/// Check one number already read from JSON: finite and within the library's range.
/// The messages come from softmotion::describe so that CLI and library agree.
bool check_number(double x, Field field, int axis, CliError& error) {
  if (!std::isfinite(x)) {
    error = CliError{to_string(Result::ErrorNotFinite), describe(Validation{Result::ErrorNotFinite, field, axis, x, 0.0})};
    return false;
  }
  if (std::fabs(x) > tolerance::kMaxMagnitude) {
    error = CliError{to_string(Result::ErrorOutOfRange),
                     describe(Validation{Result::ErrorOutOfRange, field, axis, x, tolerance::kMaxMagnitude})};
    return false;
  }
  return true;
}

CliError overflow_error(Field field, int axis, const std::string& token) {
  const double inf = token.front() == '-' ? -std::numeric_limits<double>::infinity()
                                          : std::numeric_limits<double>::infinity();
  return CliError{to_string(Result::ErrorNotFinite),
                  describe(Validation{Result::ErrorNotFinite, field, axis, inf, 0.0}) + ": the JSON number " + token +
                      " overflows a double"};
}

/// Read the per-axis array `value` of `field` into `out`.
bool read_axis_array(const Json& value, Field field, const Overflows& overflows, std::vector<double>& out,
                     CliError& error) {
  const char* name = field_name(field);
  if (!value.is_array()) {
    // A bare number is refused on purpose: accepting it would make a typo in a
    // multi-axis line (a forgotten bracket) silently mean "one axis".
    const auto overflow = overflows.find(name);
    const bool bare_number = value.is_number() || (value.is_null() && overflow != overflows.end());
    const std::string example = value.is_number() ? value.dump() : bare_number ? overflow->second : "1.0";
    error = CliError{kErrorInvalidType,
                     std::string(name) + " must be an array with one number per axis (e.g. [" + example + "]), " +
                         (bare_number ? std::string("not a bare number") : "got " + std::string(value.type_name()))};
    return false;
  }
  out.clear();
  out.reserve(value.size());
  for (std::size_t i = 0; i < value.size(); ++i) {
    const Json& element = value[i];
    const int axis = static_cast<int>(i);
    if (!element.is_number()) {
      const auto overflow = overflows.find(indexed(name, i));
      if (element.is_null() && overflow != overflows.end()) {
        error = overflow_error(field, axis, overflow->second);
      } else {
        error = CliError{kErrorInvalidType, indexed(name, i) + " must be a number, got " +
                                                std::string(element.type_name()) + " " + element.dump()};
      }
      return false;
    }
    const double x = element.get<double>();
    if (!check_number(x, field, axis, error)) return false;
    out.push_back(x);
  }
  return true;
}

/// Read an enumerated option (a string among `names`); `index` receives its position.
template <std::size_t N>
bool read_option(const Json& object, Field field, const char* const (&names)[N], std::size_t& index,
                 CliError& error) {
  const char* name = field_name(field);
  const auto it = object.find(name);
  if (it == object.end()) return true;  // keep the default
  std::string allowed;
  for (std::size_t i = 0; i < N; ++i) allowed += std::string(i == 0 ? "" : ", ") + "\"" + names[i] + "\"";
  if (!it->is_string()) {
    error = CliError{kErrorInvalidType, std::string(name) + " must be a string, one of " + allowed + "; got " +
                                            std::string(it->type_name()) + " " + it->dump()};
    return false;
  }
  const std::string& s = it->get_ref<const std::string&>();
  for (std::size_t i = 0; i < N; ++i) {
    if (s == names[i]) {
      index = i;
      return true;
    }
  }
  error = CliError{to_string(Result::ErrorInvalidOption),
                   std::string(name) + " = " + it->dump() + " is not one of " + allowed};
  return false;
}

bool read_options(const Json& object, CliProblem& p, CliError& error) {
  static const char* const kInterfaces[] = {"position", "velocity"};
  static const char* const kSyncs[] = {"time", "time_if_necessary", "phase", "none"};
  static const char* const kDiscretizations[] = {"continuous", "discrete"};
  std::size_t sync = 0, discretization = 0;
  // control_interface: one string for every axis, or an array with one per axis.
  const auto ci = object.find(field_name(Field::ControlInterface));
  if (ci != object.end() && ci->is_array()) {
    for (std::size_t i = 0; i < ci->size(); ++i) {
      const Json& e = (*ci)[i];
      const std::string name = std::string(field_name(Field::ControlInterface)) + "[" + std::to_string(i) + "]";
      if (!e.is_string() || (e != "position" && e != "velocity")) {
        error = CliError{e.is_string() ? to_string(Result::ErrorInvalidOption) : kErrorInvalidType,
                         name + " = " + e.dump() + " is not one of \"position\", \"velocity\""};
        return false;
      }
      p.per_axis_control_interface.push_back(e == "position" ? ControlInterface::Position : ControlInterface::Velocity);
    }
    bool all_velocity = !p.per_axis_control_interface.empty();
    for (ControlInterface c : p.per_axis_control_interface) all_velocity = all_velocity && c == ControlInterface::Velocity;
    p.control_interface = all_velocity ? ControlInterface::Velocity : ControlInterface::Position;
  } else {
    std::size_t interface = 0;
    if (!read_option(object, Field::ControlInterface, kInterfaces, interface, error)) return false;
    p.control_interface = interface == 0 ? ControlInterface::Position : ControlInterface::Velocity;
  }
  if (!read_option(object, Field::Synchronization, kSyncs, sync, error)) return false;
  if (!read_option(object, Field::DurationDiscretization, kDiscretizations, discretization, error)) return false;
  const Synchronization syncs[] = {Synchronization::Time, Synchronization::TimeIfNecessary, Synchronization::Phase,
                                   Synchronization::None};
  p.synchronization = syncs[sync];
  p.duration_discretization =
      discretization == 0 ? DurationDiscretization::Continuous : DurationDiscretization::Discrete;
  if (const auto h = object.find("require_holdable_target"); h != object.end()) {
    if (!h->is_boolean()) {
      error = CliError{kErrorInvalidType, "require_holdable_target must be true or false, got " +
                                              std::string(h->type_name()) + " " + h->dump()};
      return false;
    }
    p.require_holdable_target = h->get<bool>();
  }
  return true;
}

/// A number for the whole motion (not per axis): minimum_duration, control_period,
/// the values of a norm_limits object. Ranges are the library's business.
bool read_scalar(const Json& object, const char* name, Field field, const Overflows& overflows, double& out,
                 CliError& error) {
  const auto it = object.find(name);
  if (it == object.end()) return true;
  if (!it->is_number()) {
    const auto overflow = overflows.find(name);
    if (it->is_null() && overflow != overflows.end()) {
      error = overflow_error(field, -1, overflow->second);
    } else {
      error = CliError{kErrorInvalidType, std::string(name) + " must be a number (one for the whole motion), got " +
                                              std::string(it->type_name()) + " " + it->dump()};
    }
    return false;
  }
  out = it->get<double>();
  return check_number(out, field, -1, error);
}

/// "intermediate_positions": [[…one number per axis…], …] and "stop_at_via": [k, …]
/// (indices into intermediate_positions). Read after the per-axis arrays.
bool read_path(const Json& object, const Overflows& overflows, CliProblem& p, CliError& error) {
  const char* name = field_name(Field::IntermediatePositions);
  const auto it = object.find(name);
  if (it == object.end()) return true;
  if (!it->is_array()) {
    error = CliError{kErrorInvalidType, std::string(name) + " must be an array of points (arrays of one number per "
                                        "axis), got " + it->dump()};
    return false;
  }
  for (std::size_t k = 0; k < it->size(); ++k) {
    std::vector<double> point;
    const std::string key = std::string(name) + "[" + std::to_string(k) + "]";
    const Json& e = (*it)[k];
    if (!e.is_array()) {
      error = CliError{kErrorInvalidType, key + " must be an array of one number per axis, got " + e.dump()};
      return false;
    }
    for (std::size_t i = 0; i < e.size(); ++i) {
      const std::string path = key + "[" + std::to_string(i) + "]";
      if (!e[i].is_number()) {
        const auto overflow = overflows.find(path);
        error = e[i].is_null() && overflow != overflows.end()
                    ? CliError{to_string(Result::ErrorNotFinite), path + " is not finite: the JSON number " +
                                                                      overflow->second + " overflows a double"}
                    : CliError{kErrorInvalidType, path + " must be a number, got " + e[i].dump()};
        return false;
      }
      point.push_back(e[i].get<double>());
      if (!std::isfinite(point.back()) || std::fabs(point.back()) > tolerance::kMaxMagnitude) {
        error = CliError{to_string(std::isfinite(point.back()) ? Result::ErrorOutOfRange : Result::ErrorNotFinite),
                         path + " = " + e[i].dump() + " is not a finite number within 1e12"};
        return false;
      }
    }
    if (point.size() != p.axis_count()) {
      error = CliError{to_string(Result::ErrorSizeMismatch), key + " has " + entries(point.size()) +
                                                                 " but the problem has " + entries(p.axis_count())};
      return false;
    }
    p.intermediate_positions.push_back(std::move(point));
  }
  const auto st = object.find("stop_at_via");
  if (st != object.end()) {
    if (!st->is_array()) {
      error = CliError{kErrorInvalidType, "stop_at_via must be an array of indices into intermediate_positions"};
      return false;
    }
    for (const Json& e : *st) {
      if (!e.is_number_integer() || e.get<long long>() < 0 ||
          e.get<long long>() >= static_cast<long long>(p.intermediate_positions.size())) {
        error = CliError{to_string(Result::ErrorInvalidWaypoint),
                         "stop_at_via entry " + e.dump() + " is not an index into intermediate_positions"};
        return false;
      }
      p.stop_at_via.push_back(static_cast<int>(e.get<long long>()));
    }
  }
  return true;
}

/// "norm_limits": true (the smallest per-axis limit of each kind bounds the norm)
/// or {"max_velocity": …, "max_acceleration": …, "max_jerk": …}. Read after the arrays.
bool read_norm_limits(const Json& object, const Overflows& overflows, CliProblem& p, CliError& error) {
  const auto it = object.find("norm_limits");
  if (it == object.end() || (it->is_boolean() && !it->get<bool>())) return true;
  p.has_norm_limits = true;
  if (it->is_boolean()) {
    p.norm_limits.max_velocity = *std::min_element(p.max_velocity.begin(), p.max_velocity.end());
    p.norm_limits.max_acceleration = *std::min_element(p.max_acceleration.begin(), p.max_acceleration.end());
    p.norm_limits.max_jerk = *std::min_element(p.max_jerk.begin(), p.max_jerk.end());
    return true;
  }
  if (!it->is_object()) {
    error = CliError{kErrorInvalidType, "norm_limits must be true/false or an object {\"max_velocity\": …, "
                                        "\"max_acceleration\": …, \"max_jerk\": …}, got " + it->dump()};
    return false;
  }
  const char* keys[3] = {"max_velocity", "max_acceleration", "max_jerk"};
  const Field fields[3] = {Field::NormMaxVelocity, Field::NormMaxAcceleration, Field::NormMaxJerk};
  double* values[3] = {&p.norm_limits.max_velocity, &p.norm_limits.max_acceleration, &p.norm_limits.max_jerk};
  for (int k = 0; k < 3; ++k) {
    if (it->find(keys[k]) == it->end()) {
      error = CliError{kErrorMissingField, std::string("missing field norm_limits.") + keys[k]};
      return false;
    }
    if (!read_scalar(*it, keys[k], fields[k], overflows, *values[k], error)) return false;
  }
  return true;
}

/// Every present per-axis array has the length of the first one; fill the
/// omitted ones with their defaults.
bool check_sizes_and_fill_defaults(CliProblem& p, const bool (&present)[std::size(kAxisFields)], CliError& error) {
  const char* reference = nullptr;
  std::size_t n = 0;
  for (std::size_t f = 0; f < std::size(kAxisFields); ++f) {
    if (!present[f]) continue;
    const char* name = field_name(kAxisFields[f].field);
    const std::size_t size = (p.*kAxisFields[f].member).size();
    if (reference == nullptr) {
      reference = name;
      n = size;
      if (n == 0) {
        error = CliError{to_string(Result::ErrorSizeMismatch),
                         std::string(name) + " is empty: every per-axis array needs one entry per axis (at least one axis)"};
        return false;
      }
    } else if (size != n) {
      error = CliError{to_string(Result::ErrorSizeMismatch),
                       std::string(name) + " has " + entries(size) + " but " + reference + " has " + entries(n) +
                           ": every per-axis array needs one entry per axis"};
      return false;
    }
  }
  for (std::size_t f = 0; f < std::size(kAxisFields); ++f) {
    if (present[f]) continue;
    std::vector<double>& v = p.*kAxisFields[f].member;
    switch (kAxisFields[f].field) {
      case Field::MinVelocity:
        v.resize(n);
        for (std::size_t i = 0; i < n; ++i) v[i] = -p.max_velocity[i];
        break;
      case Field::MinAcceleration:
        v.resize(n);
        for (std::size_t i = 0; i < n; ++i) v[i] = -p.max_acceleration[i];
        break;
      case Field::TargetPosition:
        // Velocity interface: the position is free; the current one keeps
        // validation of the (unused) target state trivially satisfied.
        v = p.current_position;
        break;
      default:
        v.assign(n, 0.0);  // velocities and accelerations default to 0
        break;
    }
  }
  return true;
}

bool read_problem(const Json& object, const Overflows& overflows, CliProblem& p, CliError& error) {
  if (!read_options(object, p, error)) return false;
  bool present[std::size(kAxisFields)] = {};
  for (std::size_t f = 0; f < std::size(kAxisFields); ++f) {
    const FieldSpec& spec = kAxisFields[f];
    const char* name = field_name(spec.field);
    const auto it = object.find(name);
    if (it == object.end()) {
      const bool required = spec.need == Need::Required ||
                            (spec.need == Need::RequiredForPosition && p.control_interface == ControlInterface::Position);
      if (required) {
        error = CliError{kErrorMissingField, std::string("missing field ") + name +
                                                 " (an array with one number per axis, e.g. \"" + name + "\": [1.0])"};
        return false;
      }
      continue;
    }
    // In the velocity interface a given target_position is still checked:
    // a malformed one is more likely a mistake than something to ignore.
    if (!read_axis_array(*it, spec.field, overflows, p.*spec.member, error)) return false;
    present[f] = true;
  }
  if (!read_scalar(object, field_name(Field::MinimumDuration), Field::MinimumDuration, overflows, p.minimum_duration,
                   error) ||
      !read_scalar(object, field_name(Field::ControlPeriod), Field::ControlPeriod, overflows, p.control_period, error)) {
    return false;
  }
  if (!read_scalar(object, field_name(Field::CornerTolerance), Field::CornerTolerance, overflows, p.corner_tolerance,
                   error)) {
    return false;
  }
  if (!check_sizes_and_fill_defaults(p, present, error)) return false;
  if (!read_path(object, overflows, p, error)) return false;
  if (!p.per_axis_control_interface.empty() && p.per_axis_control_interface.size() != p.axis_count()) {
    error = CliError{to_string(Result::ErrorSizeMismatch),
                     "control_interface has " + entries(p.per_axis_control_interface.size()) + " but the problem has " +
                         entries(p.axis_count()) + ": give one string for every axis or one per axis"};
    return false;
  }
  return read_norm_limits(object, overflows, p, error);
}

}  // namespace

bool is_blank(const std::string& line) noexcept {
  for (const char c : line) {
    if (c != ' ' && c != '\t' && c != '\r' && c != '\n') return false;
  }
  return true;
}

ParsedLine parse_problem_line(const std::string& line) {
  ParsedLine out;
  Json dom;
  Overflows overflows;
  if (!parse_dom(line, dom, overflows, out.error)) return out;
  if (!dom.is_object()) {
    out.error = CliError{kErrorInvalidType, std::string("a problem must be a JSON object, got ") + dom.type_name()};
    return out;
  }
  // The id first, so that every later error still carries it.
  if (const auto id = dom.find("id"); id != dom.end()) out.id = *id;
  if (is_pose_problem(dom)) {
    out.is_pose = true;
    out.ok = read_pose_problem(dom, overflows, out.pose, out.error);
    return out;
  }
  out.ok = read_problem(dom, overflows, out.problem, out.error);
  return out;
}

}  // namespace softmotion::cli
