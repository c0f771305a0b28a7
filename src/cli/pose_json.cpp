// softmotion CLI — pose problems (the parsing, the calculation and the answer).
#include "pose_json.hpp"

#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "answer_json.hpp"
#include "problem_json.hpp"
#include "softmotion/pose/pose_planner.hpp"

namespace softmotion::cli {

namespace {

std::string dump(const Json& j) { return j.dump(-1, ' ', false, Json::error_handler_t::replace); }

/// Read `key` of `object` (a JSON array of `n` numbers) into `out`; `path` names it.
/// Missing: true and `present` false. Every number must be a double (an overflowing
/// one is error_not_finite); ranges are validate(PoseInput)'s business.
bool read_numbers(const Json& object, const char* key, const std::string& path, std::size_t n,
                  const OverflowPaths& overflows, double* out, bool& present, CliError& error) {
  present = false;
  const auto it = object.find(key);
  if (it == object.end()) return true;
  if (!it->is_array()) {
    error = CliError{kErrorInvalidType, path + " must be an array of " + std::to_string(n) + " numbers, got " +
                                            std::string(it->type_name()) + " " + dump(*it)};
    return false;
  }
  if (it->size() != n) {
    error = CliError{to_string(Result::ErrorSizeMismatch), path + " has " + std::to_string(it->size()) +
                                                               " entries, expected " + std::to_string(n)};
    return false;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Json& e = (*it)[i];
    const std::string where = path + "[" + std::to_string(i) + "]";
    if (!e.is_number()) {
      const auto overflow = overflows.find(where);
      error = e.is_null() && overflow != overflows.end()
                  ? CliError{to_string(Result::ErrorNotFinite),
                             where + " is not finite: the JSON number " + overflow->second + " overflows a double"}
                  : CliError{kErrorInvalidType, where + " must be a number, got " + dump(e)};
      return false;
    }
    out[i] = e.get<double>();
  }
  present = true;
  return true;
}

bool read_vector3(const Json& object, const char* key, const std::string& path, const OverflowPaths& overflows,
                  Eigen::Vector3d& v, bool required, CliError& error) {
  bool present = false;
  double x[3];
  if (!read_numbers(object, key, path, 3, overflows, x, present, error)) return false;
  if (!present) {
    if (!required) return true;
    error = CliError{kErrorMissingField, "missing field " + path + " (an array of 3 numbers)"};
    return false;
  }
  v = Eigen::Vector3d(x[0], x[1], x[2]);
  return true;
}

bool read_object(const Json& object, const char* key, const Json*& out, bool required, const char* example,
                 CliError& error) {
  out = nullptr;
  const auto it = object.find(key);
  if (it == object.end()) {
    if (required) error = CliError{kErrorMissingField, std::string("missing field ") + key + " (" + example + ")"};
    return !required;
  }
  if (!it->is_object()) {
    error = CliError{kErrorInvalidType, std::string(key) + " must be an object " + example + ", got " + dump(*it)};
    return false;
  }
  out = &*it;
  return true;
}

/// {"position":[x,y,z],"orientation":[w,x,y,z]} (both required).
bool read_pose(const Json& j, const std::string& path, const OverflowPaths& overflows, Pose& pose, CliError& error) {
  if (!j.is_object()) {
    error = CliError{kErrorInvalidType, path + " must be an object {\"position\":[x,y,z],\"orientation\":[w,x,y,z]}, got " +
                                            dump(j)};
    return false;
  }
  if (!read_vector3(j, "position", path + ".position", overflows, pose.position, true, error)) return false;
  double q[4];
  bool present = false;
  if (!read_numbers(j, "orientation", path + ".orientation", 4, overflows, q, present, error)) return false;
  if (!present) {
    error = CliError{kErrorMissingField, "missing field " + path + ".orientation (a unit quaternion [w, x, y, z])"};
    return false;
  }
  pose.orientation = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
  return true;
}

/// {"linear":[…],"angular":[…]} (both optional, default 0).
bool read_twist(const Json& object, const char* key, const OverflowPaths& overflows, Twist& twist, CliError& error) {
  const Json* j = nullptr;
  if (!read_object(object, key, j, false, "{\"linear\":[…],\"angular\":[…]}", error)) return false;
  if (j == nullptr) return true;
  const std::string k = key;
  return read_vector3(*j, "linear", k + ".linear", overflows, twist.linear, false, error) &&
         read_vector3(*j, "angular", k + ".angular", overflows, twist.angular, false, error);
}

bool read_scalar(const Json& j, const char* key, const std::string& path, const OverflowPaths& overflows, double& x,
                 bool required, CliError& error) {
  const auto it = j.find(key);
  if (it == j.end()) {
    if (required) error = CliError{kErrorMissingField, "missing field " + path};
    return !required;
  }
  if (!it->is_number()) {
    const auto overflow = overflows.find(path);
    error = it->is_null() && overflow != overflows.end()
                ? CliError{to_string(Result::ErrorNotFinite),
                           path + " is not finite: the JSON number " + overflow->second + " overflows a double"}
                : CliError{kErrorInvalidType, path + " must be a number, got " + dump(*it)};
    return false;
  }
  x = it->get<double>();
  return true;
}

bool read_limits(const Json& object, const OverflowPaths& overflows, PoseLimits& l, CliError& error) {
  const Json* angular = nullptr;
  if (!read_object(object, "angular_limits", angular, true,
                   "{\"max_velocity\":…,\"max_acceleration\":…,\"max_jerk\":…} on |ω|, |α|, |dα/dt|", error)) {
    return false;
  }
  if (!read_scalar(*angular, "max_velocity", "angular_limits.max_velocity", overflows, l.max_angular_velocity, true,
                   error) ||
      !read_scalar(*angular, "max_acceleration", "angular_limits.max_acceleration", overflows,
                   l.max_angular_acceleration, true, error) ||
      !read_scalar(*angular, "max_jerk", "angular_limits.max_jerk", overflows, l.max_angular_jerk, true, error)) {
    return false;
  }
  const Json* linear = nullptr;
  const Json* norm = nullptr;
  if (!read_object(object, "linear_limits", linear, false, "{\"max_velocity\":[…3],…}", error) ||
      !read_object(object, "linear_norm_limits", norm, false, "{\"max_velocity\":…,…}", error)) {
    return false;
  }
  if (linear == nullptr && norm == nullptr) {
    error = CliError{kErrorMissingField,
                     "missing field linear_limits (per axis: {\"max_velocity\":[…3],\"max_acceleration\":[…3],"
                     "\"max_jerk\":[…3]}) or linear_norm_limits (on |v|, |a|, |j|: {\"max_velocity\":…,…})"};
    return false;
  }
  if (linear != nullptr &&
      (!read_vector3(*linear, "max_velocity", "linear_limits.max_velocity", overflows, l.max_linear_velocity, true,
                     error) ||
       !read_vector3(*linear, "max_acceleration", "linear_limits.max_acceleration", overflows,
                     l.max_linear_acceleration, true, error) ||
       !read_vector3(*linear, "max_jerk", "linear_limits.max_jerk", overflows, l.max_linear_jerk, true, error))) {
    return false;
  }
  if (norm != nullptr) {
    NormLimits n;
    if (!read_scalar(*norm, "max_velocity", "linear_norm_limits.max_velocity", overflows, n.max_velocity, true,
                     error) ||
        !read_scalar(*norm, "max_acceleration", "linear_norm_limits.max_acceleration", overflows, n.max_acceleration,
                     true, error) ||
        !read_scalar(*norm, "max_jerk", "linear_norm_limits.max_jerk", overflows, n.max_jerk, true, error)) {
      return false;
    }
    l.linear_norm_limits = n;
  }
  return true;
}

bool read_option(const Json& object, const char* key, const char* a, const char* b, int& index, CliError& error) {
  const auto it = object.find(key);
  if (it == object.end()) return true;
  const std::string allowed = std::string("\"") + a + "\", \"" + b + "\"";
  if (!it->is_string()) {
    error = CliError{kErrorInvalidType, std::string(key) + " must be a string, one of " + allowed + "; got " + dump(*it)};
    return false;
  }
  if (*it == a) {
    index = 0;
  } else if (*it == b) {
    index = 1;
  } else {
    error = CliError{to_string(Result::ErrorInvalidOption),
                     std::string(key) + " = " + dump(*it) + " is not one of " + allowed + " for a pose problem"};
    return false;
  }
  return true;
}

Json vec(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }
Json quat(const Eigen::Quaterniond& q) { return Json::array({q.w(), q.x(), q.y(), q.z()}); }

double sample_time(std::size_t k, std::size_t count, double dt, double duration) {
  return k + 1 == count ? duration : static_cast<double>(k) * dt;
}

}  // namespace

bool is_pose_problem(const Json& object) { return object.is_object() && object.contains("current_pose"); }

bool read_pose_problem(const Json& object, const OverflowPaths& overflows, CliPoseProblem& p, CliError& error) {
  PoseInput& in = p.input;
  int interface = 0, sync = 0;
  if (!read_option(object, "control_interface", "position", "velocity", interface, error) ||
      !read_option(object, "synchronization", "time", "phase", sync, error)) {
    return false;
  }
  in.control_interface = interface == 0 ? ControlInterface::Position : ControlInterface::Velocity;
  in.synchronization = sync == 0 ? PoseSynchronization::Time : PoseSynchronization::Phase;
  if (!read_pose(object.at("current_pose"), "current_pose", overflows, in.current_pose, error)) return false;
  const auto target = object.find("target_pose");
  if (target != object.end()) {
    if (!read_pose(*target, "target_pose", overflows, in.target_pose, error)) return false;
  } else if (in.control_interface == ControlInterface::Position) {
    error = CliError{kErrorMissingField,
                     "missing field target_pose ({\"position\":[x,y,z],\"orientation\":[w,x,y,z]}; not needed with "
                     "control_interface \"velocity\")"};
    return false;
  } else {
    in.target_pose = in.current_pose;
  }
  if (!read_twist(object, "current_twist", overflows, in.current_twist, error) ||
      !read_twist(object, "current_twist_rate", overflows, in.current_twist_rate, error) ||
      !read_twist(object, "target_twist", overflows, in.target_twist, error) ||
      !read_twist(object, "target_twist_rate", overflows, in.target_twist_rate, error) ||
      !read_limits(object, overflows, in.limits, error) ||
      !read_scalar(object, "minimum_duration", "minimum_duration", overflows, in.minimum_duration, false, error) ||
      !read_scalar(object, "corner_tolerance", "corner_tolerance", overflows, p.corner_tolerance, false, error)) {
    return false;
  }
  const auto via = object.find("intermediate_poses");
  if (via != object.end()) {
    if (!via->is_array()) {
      error = CliError{kErrorInvalidType, "intermediate_poses must be an array of poses, got " + dump(*via)};
      return false;
    }
    for (std::size_t k = 0; k < via->size(); ++k) {
      Pose pose;
      if (!read_pose((*via)[k], "intermediate_poses[" + std::to_string(k) + "]", overflows, pose, error)) return false;
      p.intermediate_poses.push_back(pose);
    }
    const auto stop = object.find("stop_at_via");
    if (stop != object.end()) {
      if (!stop->is_array()) {
        error = CliError{kErrorInvalidType, "stop_at_via must be an array of indices into intermediate_poses"};
        return false;
      }
      for (const Json& e : *stop) {
        if (!e.is_number_integer() || e.get<long long>() < 0 ||
            e.get<long long>() >= static_cast<long long>(p.intermediate_poses.size())) {
          error = CliError{to_string(Result::ErrorInvalidWaypoint),
                           "stop_at_via entry " + dump(e) + " is not an index into intermediate_poses"};
          return false;
        }
        p.stop_at_via.push_back(static_cast<int>(e.get<long long>()));
      }
    }
  }
  return true;
}

void calculate_pose(const CliPoseProblem& p, CliPoseAnswer& answer) {
  answer.ok = false;
  answer.is_path = !p.intermediate_poses.empty();
  Validation details;
  Result r;
  if (answer.is_path) {
    const PoseInput& in = p.input;
    if (!detail::rest_to_rest(in)) {
      answer.result = to_string(Result::ErrorInvalidOption);
      answer.message = "a path through intermediate_poses starts and ends at rest under position control: the "
                       "current and target twists and twist rates must be 0";
      return;
    }
    PosePathInput path;
    path.limits = in.limits;
    path.poses.push_back(in.current_pose);
    for (const Pose& q : p.intermediate_poses) path.poses.push_back(q);
    path.poses.push_back(in.target_pose);
    path.corner_tolerance = p.corner_tolerance;
    for (int k : p.stop_at_via) path.stop_at.push_back(k + 1);
    // The current and target poses and the limits as for a move; each via pose by its index.
    Validation v = validate(in);
    for (std::size_t k = 0; k < p.intermediate_poses.size() && v.ok(); ++k) {
      v = detail::check_quaternion(p.intermediate_poses[k].orientation, Field::IntermediatePoses);
      v.axis = static_cast<int>(k);
    }
    r = v.ok() ? plan_pose_path(path, answer.path, &details) : v.code;
    if (!v.ok()) details = v;
  } else {
    r = plan_pose(p.input, answer.move, &details);
  }
  if (r != Result::Finished) {
    answer.result = to_string(r);
    answer.message = describe(details);
    if (r == Result::ErrorNoSolution) answer.message += ": this is a bug, please report the input line";
    return;
  }
  answer.ok = true;
}

void write_pose_answer(std::ostream& out, const Json& id, const CliPoseAnswer& a, const OutputOptions& options) {
  Json j = Json::object();
  j["id"] = id;
  j["result"] = kResultOk;
  j["duration"] = a.duration();
  if (a.is_path) {
    j["duration_stop_at_via"] = a.path.coordinates().duration_stop_at_via();
    const AngularBounds& b = a.path.angular_bounds();
    j["angular_bounds"] = {{"max_velocity", b.max_velocity}, {"max_acceleration", b.max_acceleration},
                           {"max_jerk", b.max_jerk}};
  } else {
    const PoseTrajectory& t = a.move;
    j["method"] = t.method() == PoseMethod::FixedAxis ? "fixed_axis" : "rotation_vector";
    j["synchronization"] = t.synchronization() == PoseSynchronization::Phase ? "phase" : "time";
    j["rotation_angle"] = t.rotation_angle();
    j["rotation_axis"] = vec(t.rotation_axis());
    j["translation_length"] = t.translation_length();
    j["limits_certified"] = t.limits_certified();
    const AngularBounds& b = t.angular_bounds();
    j["angular_bounds"] = {{"max_velocity", b.max_velocity}, {"max_acceleration", b.max_acceleration},
                           {"max_jerk", b.max_jerk}};
    if (options.profiles) {
      const PoseChart& c = t.chart();
      Json chart = Json::object();
      chart["anchor_position"] = vec(c.anchor_position);
      chart["reference_orientation"] = quat(c.reference_orientation);
      Json tb = Json::array(), rb = Json::array();
      for (int col = 0; col < 3; ++col) {
        tb.push_back(vec(c.translation_basis.col(col)));
        rb.push_back(vec(c.rotation_basis.col(col)));
      }
      chart["translation_basis"] = std::move(tb);  // columns: world directions of the chart axes 0-2
      chart["rotation_basis"] = std::move(rb);     // columns: rotation-vector directions of axes 3-5 (Q_ref frame)
      j["chart"] = std::move(chart);
      Json profiles = Json::array();
      for (int i = 0; i < 6; ++i) {
        const Profile& p = t.coordinates().profile(i);
        Json phases = Json::array();
        for (int k = 0; k < p.phase_count(); ++k) phases.push_back(Json::array({p.phase(k).duration, p.phase(k).jerk}));
        profiles.push_back({{"p", p.start_state().position}, {"v", p.start_state().velocity},
                            {"a", p.start_state().acceleration}, {"brake_phases", p.brake_phase_count()},
                            {"phases", std::move(phases)}});
      }
      j["profiles"] = std::move(profiles);
    }
  }
  std::size_t count = 0;
  if (options.sample_period > 0.0 && sample_count(a.duration(), options.sample_period, count)) {
    Json s = Json::object();
    Json t = Json::array(), pos = Json::array(), ori = Json::array(), lv = Json::array(), av = Json::array(),
         la = Json::array(), aa = Json::array(), lj = Json::array(), aj = Json::array();
    for (std::size_t k = 0; k < count; ++k) {
      const double time = sample_time(k, count, options.sample_period, a.duration());
      const PoseState st = a.is_path ? a.path.at_time(time) : a.move.at_time(time);
      t.push_back(time);
      pos.push_back(vec(st.pose.position));
      ori.push_back(quat(st.pose.orientation));
      lv.push_back(vec(st.twist.linear));
      av.push_back(vec(st.twist.angular));
      la.push_back(vec(st.twist_rate.linear));
      aa.push_back(vec(st.twist_rate.angular));
      lj.push_back(vec(st.twist_jerk.linear));
      aj.push_back(vec(st.twist_jerk.angular));
    }
    s["t"] = std::move(t);
    s["position"] = std::move(pos);
    s["orientation"] = std::move(ori);
    s["linear_velocity"] = std::move(lv);
    s["angular_velocity"] = std::move(av);
    s["linear_acceleration"] = std::move(la);
    s["angular_acceleration"] = std::move(aa);
    s["linear_jerk"] = std::move(lj);
    s["angular_jerk"] = std::move(aj);
    j["samples"] = std::move(s);
  }
  out << dump(j) << '\n' << std::flush;
}

}  // namespace softmotion::cli
