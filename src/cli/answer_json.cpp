// softmotion CLI — calculation result → one JSON line (the output layer).
#include "answer_json.hpp"

#include <cmath>
#include <string>

namespace softmotion::cli {

namespace {

// Replace, not throw, on invalid UTF-8: an error message may quote bytes of a
// malformed input line, and the answer must still be printed.
std::string dump(const Json& j) { return j.dump(-1, ' ', false, Json::error_handler_t::replace); }

Json profile_json(const Profile& profile) {
  const State& s = profile.start_state();
  Json phases = Json::array();
  for (int i = 0; i < profile.phase_count(); ++i) {
    const Phase ph = profile.phase(i);
    phases.push_back(Json::array({ph.duration, ph.jerk}));
  }
  Json j = Json::object();
  j["p"] = s.position;
  j["v"] = s.velocity;
  j["a"] = s.acceleration;
  j["brake_phases"] = profile.brake_phase_count();
  j["phases"] = std::move(phases);
  return j;
}

/// Appends numbers to a buffer in nlohmann's formatting and writes the buffer
/// out in chunks: a million samples would otherwise need a DOM of ~100 bytes
/// per number.
class NumberWriter {
 public:
  explicit NumberWriter(std::ostream& out) : out_(out) {}
  NumberWriter(const NumberWriter&) = delete;
  NumberWriter& operator=(const NumberWriter&) = delete;
  ~NumberWriter() { flush(); }

  void text(const char* s) { append(s); }
  void number(double x) { append(Json(x).dump()); }
  void flush() {
    out_ << buf_;
    buf_.clear();
  }

 private:
  template <typename S>
  void append(const S& s) {
    buf_ += s;
    if (buf_.size() > (1u << 16)) flush();
  }

  std::ostream& out_;
  std::string buf_;
};

double sample_time(std::size_t k, std::size_t count, double dt, double duration) {
  // k dt, not a running sum: no drift; the last sample is the duration itself.
  return k + 1 == count ? duration : static_cast<double>(k) * dt;
}

/// One axis of a path: the start state and the phases of every section in turn.
Json path_profile_json(const PathTrajectory<Dynamic>& path, int axis) {
  Json phases = Json::array();
  int brake = 0;
  for (int k = 0; k < path.section_count(); ++k) {
    const Profile& prof = path.section(k).profile(axis);
    if (k == 0) brake = prof.brake_phase_count();
    for (int i = 0; i < prof.phase_count(); ++i) phases.push_back(Json::array({prof.phase(i).duration, prof.phase(i).jerk}));
  }
  const State& s = path.section(0).profile(axis).start_state();
  Json j = Json::object();
  j["p"] = s.position;
  j["v"] = s.velocity;
  j["a"] = s.acceleration;
  j["brake_phases"] = brake;
  j["phases"] = std::move(phases);
  return j;
}

/// The paper's transition table for each via point (§IV-C) and the feasible
/// durations of each axis (Fig. 9): [[lo, hi], …], hi null when unbounded.
Json transitions_json(const PathTrajectory<Dynamic>& path) {
  Json out = Json::array();
  for (const TransitionReport<Dynamic>& t : path.transitions()) {
    Json j = Json::object();
    j["via"] = t.via;
    j["stopped"] = t.stopped;
    Json axes = Json::array();
    if (!t.stopped) {
      for (int i = 0; i < t.v_in.size(); ++i) {
        Json a = Json::object();
        a["v_in"] = t.v_in[i];
        a["v_out"] = t.v_out[i];
        a["distance"] = t.distance[i];
        a["t_opt"] = t.t_opt[i];
        a["t_stop"] = t.t_stop;
        const DurationSet& f = t.feasible[static_cast<std::size_t>(i)];
        Json intervals = Json::array();
        double lo = f.t_min;
        for (int b = 0; b < f.n_blocked; ++b) {
          intervals.push_back(Json::array({lo, f.blocked[b].lo}));
          lo = f.blocked[b].hi;
        }
        if (std::isfinite(lo)) intervals.push_back(Json::array({lo, nullptr}));
        a["feasible"] = std::move(intervals);
        axes.push_back(std::move(a));
      }
    }
    j["axes"] = std::move(axes);
    j["t_imp"] = t.t_imp;
    j["t_stop"] = t.t_stop;
    j["corner_deviation"] = t.corner_deviation;
    j["speed_factor"] = t.speed_factor;
    out.push_back(std::move(j));
  }
  return out;
}

/// `"samples":{"t":[…],"p":[[…per axis…]…],"v":…,"a":…,"j":…}`
void write_samples(NumberWriter& w, const CliAnswer& answer, double dt, std::size_t count) {
  w.text("\"samples\":{\"t\":[");
  for (std::size_t k = 0; k < count; ++k) {
    if (k > 0) w.text(",");
    w.number(sample_time(k, count, dt, answer.duration));
  }
  w.text("]");
  static const char* const kKeys[] = {"p", "v", "a", "j"};
  for (int q = 0; q < 4; ++q) {
    w.text(",\"");
    w.text(kKeys[q]);
    w.text("\":[");
    for (std::size_t k = 0; k < count; ++k) {
      w.text(k > 0 ? ",[" : "[");
      const double t = sample_time(k, count, dt, answer.duration);
      if (answer.is_path) {
        const int n = answer.path.axes();
        Vector<Dynamic> pp(n), vv(n), aa(n), jj(n);
        answer.path.at_time(t, pp, vv, aa, jj);
        const Vector<Dynamic>* values[4] = {&pp, &vv, &aa, &jj};
        for (int axis = 0; axis < n; ++axis) {
          if (axis > 0) w.text(",");
          w.number((*values[q])[axis]);
        }
      } else {
        for (std::size_t axis = 0; axis < answer.profiles.size(); ++axis) {
          if (axis > 0) w.text(",");
          const Sample s = answer.profiles[axis].at_time(t);
          const double values[4] = {s.position, s.velocity, s.acceleration, s.jerk};
          w.number(values[q]);
        }
      }
      w.text("]");
    }
    w.text("]");
  }
  w.text("}");
}

}  // namespace

bool sample_count(double duration, double dt, std::size_t& count) noexcept {
  if (!(dt > 0.0) || !std::isfinite(dt) || !std::isfinite(duration)) return false;
  if (!(duration > 0.0)) {
    count = 1;  // the final (= initial) instant only
    return true;
  }
  const double ratio = std::ceil(duration / dt);
  if (!(ratio < 2.0 * static_cast<double>(kMaxSamples))) return false;  // keeps the cast below in range
  // m = number of k >= 0 with k dt < duration; the division may be off by one ulp.
  auto m = static_cast<std::size_t>(ratio);
  while (m > 0 && static_cast<double>(m - 1) * dt >= duration) --m;
  while (static_cast<double>(m) * dt < duration) ++m;
  if (m + 1 > kMaxSamples) return false;
  count = m + 1;
  return true;
}

void write_answer(std::ostream& out, const Json& id, const CliAnswer& answer, const OutputOptions& options) {
  Json j = Json::object();
  j["id"] = id;
  j["result"] = kResultOk;
  j["duration"] = answer.duration;
  if (answer.is_path) {
    j["duration_stop_at_via"] = answer.path.duration_stop_at_via();
    j["transitions"] = transitions_json(answer.path);
    if (options.profiles) {
      Json profiles = Json::array();
      for (int i = 0; i < answer.path.axes(); ++i) profiles.push_back(path_profile_json(answer.path, i));
      j["profiles"] = std::move(profiles);
    }
  } else {
    j["independent_min_durations"] = answer.independent_min_durations;
    // Written only when some axis ends in a state it cannot hold (the default accepts such targets).
    bool all_holdable = true;
    for (bool h : answer.end_state_holdable) all_holdable = all_holdable && h;
    if (!all_holdable) j["end_state_holdable"] = answer.end_state_holdable;
  }
  if (!answer.is_path && answer.profiles.size() > 1) {
    static const char* const kNames[] = {"time", "time_if_necessary", "phase", "none"};
    j["synchronization"] = kNames[static_cast<int>(answer.synchronization)];
    if (answer.norm_limits_per_axis) j["norm_limits_per_axis"] = true;
  }
  if (options.profiles && !answer.is_path) {
    Json profiles = Json::array();
    for (const Profile& p : answer.profiles) profiles.push_back(profile_json(p));
    j["profiles"] = std::move(profiles);
  }
  std::size_t count = 0;
  if (options.sample_period > 0.0 && sample_count(answer.duration, options.sample_period, count)) {
    // Splice the streamed samples in front of the closing brace.
    std::string head = dump(j);
    head.pop_back();
    {
      NumberWriter w(out);
      w.text(head.c_str());
      w.text(",");
      write_samples(w, answer, options.sample_period, count);
      w.text("}\n");
    }
    out.flush();
    return;
  }
  out << dump(j) << '\n' << std::flush;
}

void write_error(std::ostream& out, const Json& id, const CliError& error) {
  Json j = Json::object();
  j["id"] = id;
  j["result"] = error.result;
  j["message"] = error.message;
  out << dump(j) << '\n' << std::flush;
}

}  // namespace softmotion::cli
