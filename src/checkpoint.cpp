// Checkpoints: everything a step reads that an earlier step wrote, in binary (this machine's byte
// order; a checkpoint is for continuing a run here, not an archive format).
//   header  "IMPULSE-CHECKPOINT", format version, scene name, particle and body counts
//   clocks  time, last dt, steps, removed, rate evaluations, correction fallbacks
//   particles  every array of the ParticleSet, and the last accelerations (they bound the next
//           neighbour-list displacement)
//   integrator  which one; Verlet's phi^{n-1} and step count (the others keep none: the
//           kick-drift-kick scheme re-evaluates its rates at the first step after a restart)
//   bodies  each body's state, start state, stop flag, load and last-step accelerations;
//           Bullet's raw state if coupled
#include <cstring>

#include "impulse/errors.hpp"
#include "impulse/simulation.hpp"

namespace impulse {

namespace {

constexpr char magic[] = "IMPULSE-CHECKPOINT";
constexpr std::uint32_t format_version = 2;  // 2: the bodies' last-step accelerations

class Writer {
 public:
  explicit Writer(std::ostream& out) : out_(out) {}
  // Plain values and fixed-size Eigen vectors (their bytes are their coefficients).
  template <class T>
  void value(const T& v) {
    out_.write(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void state(const bodies::BodyState& s) {
    value(s.centre);
    value(s.angle);
    value(s.velocity);
    value(s.angular_velocity);
  }
  template <class T>
  void array(const std::vector<T>& values) {
    value<std::uint64_t>(values.size());
    out_.write(reinterpret_cast<const char*>(values.data()), static_cast<std::streamsize>(values.size() * sizeof(T)));
  }
  void text(const std::string& s) {
    value<std::uint64_t>(s.size());
    out_.write(s.data(), static_cast<std::streamsize>(s.size()));
  }

 private:
  std::ostream& out_;
};

class Reader {
 public:
  Reader(std::istream& in, std::string source) : in_(in), source_(std::move(source)) {}
  template <class T>
  T value() {
    T v;
    in_.read(reinterpret_cast<char*>(&v), sizeof v);
    check();
    return v;
  }
  bodies::BodyState state() {
    bodies::BodyState s;
    s.centre = value<Vec<2>>();
    s.angle = value<double>();
    s.velocity = value<Vec<2>>();
    s.angular_velocity = value<double>();
    return s;
  }
  // `may_be_empty`: Verlet's phi^{n-1} before its first step.
  template <class T>
  std::vector<T> array(std::uint64_t expected_size, bool may_be_empty = false) {
    const auto size = value<std::uint64_t>();
    if (size != expected_size && !(may_be_empty && size == 0)) fail("an array of " + std::to_string(size) + " entries where " +
                                    std::to_string(expected_size) + " were expected");
    std::vector<T> values(size);
    in_.read(reinterpret_cast<char*>(values.data()), static_cast<std::streamsize>(size * sizeof(T)));
    check();
    return values;
  }
  std::string text() {
    const auto size = value<std::uint64_t>();
    if (size > 4096) fail("a text of " + std::to_string(size) + " bytes");
    std::string s(size, '\0');
    in_.read(s.data(), static_cast<std::streamsize>(size));
    check();
    return s;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(source_, "", "not a checkpoint of this scene: " + what);
  }

 private:
  void check() const {
    if (!in_) throw InputError(source_, "", "the checkpoint is truncated or unreadable");
  }
  std::istream& in_;
  std::string source_;
};

}  // namespace

template <int Dim>
void Simulation<Dim>::save_checkpoint(std::ostream& out) {
  rebuild_neighbours();  // the same sorted order and list as a run that loads this
  Writer w(out);
  out.write(magic, sizeof magic);
  w.value(format_version);
  w.value(Dim);
  w.text(settings_.name);
  w.value<std::uint64_t>(particles_.size());
  w.value<std::uint64_t>(bodies_.size());
  w.value(time_);
  w.value(last_dt_);
  w.value(steps_);
  w.value(removed_);
  w.value(rate_evaluations_);
  w.value(correction_fallbacks_);
  w.array(particles_.position);
  w.array(particles_.velocity);
  w.array(particles_.density);
  w.array(particles_.pressure);
  w.array(particles_.sound_speed);
  w.array(particles_.mass);
  w.array(particles_.kind);
  w.array(particles_.id);
  std::vector<Vec<Dim>> acceleration = acceleration_;
  acceleration.resize(particles_.size(), Vec<Dim>::Zero());
  w.array(acceleration);
  const auto* verlet = std::get_if<integrators::Verlet<Dim>>(&integrator_);
  w.value<std::uint8_t>(static_cast<std::uint8_t>(integrator_.index()));
  if (verlet) {
    const auto state = verlet->state();
    w.value(state.steps);
    w.array(state.previous_velocity);
    w.array(state.previous_density);
  }
  for (const auto& body : bodies_) {
    w.text(body.name);
    w.state(body.state);
    w.state(body.start);
    w.value<std::uint8_t>(body.stopped);
    w.value(body.fluid_force);
    w.value(body.fluid_torque);
    w.value(body.acceleration);
    w.value(body.angular_acceleration);
    if (body.coupled()) w.array(bullet_->raw_state(body.bullet_index));
  }
  if (!out) throw SimulationError("cannot write the checkpoint");
}

template <int Dim>
void Simulation<Dim>::load_checkpoint(std::istream& in, const std::string& source) {
  Reader r(in, source);
  char header[sizeof magic];
  in.read(header, sizeof header);
  if (!in || std::memcmp(header, magic, sizeof magic) != 0) r.fail("it does not start with " + std::string(magic));
  if (r.value<std::uint32_t>() != format_version) r.fail("another format version");
  if (r.value<int>() != Dim) r.fail("another dimension");
  const std::string name = r.text();
  if (name != settings_.name) r.fail("it was written by scene \"" + name + "\", not \"" + settings_.name + "\"");
  const auto n = r.value<std::uint64_t>();
  if (n > particles_.size()) r.fail(std::to_string(n) + " particles, more than the scene's " + std::to_string(particles_.size()));
  if (r.value<std::uint64_t>() != bodies_.size()) r.fail("another number of bodies");
  time_ = r.value<double>();
  last_dt_ = r.value<double>();
  steps_ = r.value<std::int64_t>();
  removed_ = r.value<std::int64_t>();
  rate_evaluations_ = r.value<std::int64_t>();
  correction_fallbacks_ = r.value<std::int64_t>();
  particles_.position = r.array<Vec<Dim>>(n);
  particles_.velocity = r.array<Vec<Dim>>(n);
  particles_.density = r.array<double>(n);
  particles_.pressure = r.array<double>(n);
  particles_.sound_speed = r.array<double>(n);
  particles_.mass = r.array<double>(n);
  particles_.kind = r.array<Kind>(n);
  particles_.id = r.array<std::int64_t>(n);
  acceleration_ = r.array<Vec<Dim>>(n);
  if (r.value<std::uint8_t>() != integrator_.index()) r.fail("another integrator");
  auto* verlet = std::get_if<integrators::Verlet<Dim>>(&integrator_);
  rates_current_ = false;  // kick-drift-kick re-evaluates its rates at the restart's first step
  if (verlet) {
    typename integrators::Verlet<Dim>::State state;
    state.steps = r.value<std::int64_t>();
    state.previous_velocity = r.array<Vec<Dim>>(n, true);
    state.previous_density = r.array<double>(n, true);
    verlet->restore(std::move(state));
  }
  for (auto& body : bodies_) {
    if (r.text() != body.name) r.fail("another body where \"" + body.name + "\" was expected");
    body.state = r.state();
    body.start = r.state();
    body.stopped = r.value<std::uint8_t>() != 0;
    body.fluid_force = r.value<Vec<2>>();
    body.fluid_torque = r.value<double>();
    body.acceleration = r.value<Vec<2>>();
    body.angular_acceleration = r.value<double>();
    if (body.coupled()) bullet_->set_raw_state(body.bullet_index, r.array<double>(bodies::BulletWorld::raw_state_size));
  }
  rebuild_neighbours();  // already in cell order: the same list as the run that saved it
}

template void Simulation<2>::save_checkpoint(std::ostream&);
template void Simulation<2>::load_checkpoint(std::istream&, const std::string&);

}  // namespace impulse
