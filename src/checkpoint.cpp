// Checkpoints: everything a step reads that an earlier step wrote, in binary (this machine's byte
// order; a checkpoint is for continuing a run here, not an archive format).
//   header  "IMPULSE-CHECKPOINT", format version, scene name, particle and body counts
//   clocks  time, last dt, steps, removed, rate evaluations, correction fallbacks; the integrator
//   fields  every field the registry marks checkpointed (particles.hpp), each as its name and its
//           array: the state, the last accelerations (they bound the next neighbour-list
//           displacement) and the Verlet scheme's phi^{n-1}; an array a scene does not use is empty
//           (the kick-drift-kick scheme re-evaluates its rates at the first step after a restart)
//   bodies  each body's state, start state, stop flag, load and last-step accelerations;
//           Bullet's raw state if coupled
#include <cstring>

#include "impulse/errors.hpp"
#include "impulse/simulation.hpp"
#include "impulse/step/passes.hpp"

namespace impulse {

namespace {

constexpr char magic[] = "IMPULSE-CHECKPOINT";
constexpr std::uint32_t format_version = 3;  // 3: the fields by name, from the registry

class Writer {
 public:
  explicit Writer(std::ostream& out) : out_(out) {}
  // Plain values and fixed-size Eigen vectors (their bytes are their coefficients).
  template <class T>
  void value(const T& v) {
    out_.write(reinterpret_cast<const char*>(&v), sizeof v);
  }
  template <int Dim>
  void state(const bodies::BodyState<Dim>& s) {
    value(s.centre);
    value(s.orientation);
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
  template <int Dim>
  bodies::BodyState<Dim> state() {
    bodies::BodyState<Dim> s;
    s.centre = value<Vec<Dim>>();
    s.orientation = value<bodies::Orientation<Dim>>();
    s.velocity = value<Vec<Dim>>();
    s.angular_velocity = value<bodies::Spin<Dim>>();
    return s;
  }
  // `may_be_empty`: an array the scene does not use (yet), e.g. Verlet's phi^{n-1} before its
  // first step.
  template <class T>
  std::vector<T> array(std::uint64_t expected_size, bool may_be_empty = false) {
    const auto size = value<std::uint64_t>();
    if (size != expected_size && !(may_be_empty && size == 0))
      fail("an array of " + std::to_string(size) + " entries where " + std::to_string(expected_size) +
           " were expected");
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
  passes::rebuild_neighbours(state_);  // the same sorted order and list as a run that loads this
  // and the same first step: carried kick-drift-kick rates are summed in the old order, so both
  // runs evaluate them anew.
  state_.rates_current = false;
  const State<Dim>& s = state_;
  Writer w(out);
  out.write(magic, sizeof magic);
  w.value(format_version);
  w.value(Dim);
  w.text(settings_.name);
  w.value<std::uint64_t>(s.particles.size());
  w.value<std::uint64_t>(s.bodies.size());
  w.value(s.time);
  w.value(s.last_dt);
  w.value(s.steps);
  w.value(s.removed);
  w.value(s.rate_evaluations);
  w.value(s.correction_fallbacks);
  w.value<std::uint8_t>(static_cast<std::uint8_t>(settings_.integrator));
  s.particles.for_each_field([&](const FieldInfo& info, const auto& array) {
    if (!info.has(field::checkpointed)) return;
    w.text(info.name);
    w.array(array);
  });
  for (const auto& body : s.bodies) {
    w.text(body.name);
    w.state(body.state);
    w.state(body.start);
    w.value<std::uint8_t>(body.stopped);
    w.value(body.fluid_force);
    w.value(body.fluid_torque);
    w.value(body.acceleration);
    w.value(body.angular_acceleration);
    if (body.coupled()) w.array(s.bullet->raw_state(body.bullet_index));
  }
  if (!out) throw SimulationError("cannot write the checkpoint");
}

template <int Dim>
void Simulation<Dim>::load_checkpoint(std::istream& in, const std::string& source) {
  State<Dim>& s = state_;
  Reader r(in, source);
  char header[sizeof magic];
  in.read(header, sizeof header);
  if (!in || std::memcmp(header, magic, sizeof magic) != 0) r.fail("it does not start with " + std::string(magic));
  if (const auto version = r.value<std::uint32_t>(); version != format_version)
    throw InputError(source, "",
                     "the checkpoint has format version " + std::to_string(version) +
                         "; this build of impulse reads version " + std::to_string(format_version) +
                         " only (rerun the scene, or continue it with the build that wrote it)");
  if (r.value<int>() != Dim) r.fail("another dimension");
  const std::string name = r.text();
  if (name != settings_.name) r.fail("it was written by scene \"" + name + "\", not \"" + settings_.name + "\"");
  const auto n = r.value<std::uint64_t>();
  if (n > s.particles.size())
    r.fail(std::to_string(n) + " particles, more than the scene's " + std::to_string(s.particles.size()));
  if (r.value<std::uint64_t>() != s.bodies.size()) r.fail("another number of bodies");
  s.time = r.value<double>();
  s.last_dt = r.value<double>();
  s.steps = r.value<std::int64_t>();
  s.removed = r.value<std::int64_t>();
  s.rate_evaluations = r.value<std::int64_t>();
  s.correction_fallbacks = r.value<std::int64_t>();
  if (r.value<std::uint8_t>() != static_cast<std::uint8_t>(settings_.integrator)) r.fail("another integrator");
  s.particles.for_each_field([&](const FieldInfo& info, auto& array) {
    if (!info.has(field::checkpointed)) return;
    if (r.text() != info.name) r.fail(std::string("another field where \"") + info.name + "\" was expected");
    // An array the scene's own state holds (the particles' state) must come back whole; one it
    // has not sized yet (rates, Verlet's phi^{n-1}) may come back empty.
    array = r.array<typename std::decay_t<decltype(array)>::value_type>(n, array.empty());
  });
  s.rates_current = false;  // kick-drift-kick re-evaluates its rates at the restart's first step
  for (auto& body : s.bodies) {
    if (r.text() != body.name) r.fail("another body where \"" + body.name + "\" was expected");
    body.state = r.state<Dim>();
    body.start = r.state<Dim>();
    body.stopped = r.value<std::uint8_t>() != 0;
    body.fluid_force = r.value<Vec<Dim>>();
    body.fluid_torque = r.value<bodies::Spin<Dim>>();
    body.acceleration = r.value<Vec<Dim>>();
    body.angular_acceleration = r.value<bodies::Spin<Dim>>();
    if (body.coupled())
      s.bullet->set_raw_state(body.bullet_index, r.array<double>(bodies::BulletWorld<Dim>::raw_state_size));
  }
  passes::rebuild_neighbours(s);  // already in cell order: the same list as the run that saved it
}

template void Simulation<2>::save_checkpoint(std::ostream&);
template void Simulation<2>::load_checkpoint(std::istream&, const std::string&);
template void Simulation<3>::save_checkpoint(std::ostream&);
template void Simulation<3>::load_checkpoint(std::istream&, const std::string&);

}  // namespace impulse
