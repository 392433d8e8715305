// The fluid-body coupling: body particles follow their body's pose; the load on a body is the
// sum of the pair forces its particles feel; fluid + coupled body conserve momentum.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "impulse/bodies/body.hpp"
#include "impulse/diagnostics/conservation.hpp"
#include "impulse/errors.hpp"
#include "impulse/fluid/eos_tait.hpp"
#include "impulse/fluid/rates.hpp"
#include "impulse/kernels/wendland_c2.hpp"
#include "impulse/neighbours/neighbour_list.hpp"
#include "impulse/scene/load_scene.hpp"
#include "impulse/simulation.hpp"

using namespace impulse;

namespace {

bodies::BodySpec<2> square_body(double side, const Vec<2>& centre, bodies::Motion<2> motion) {
  bodies::BodySpec<2> spec;
  spec.name = "square";
  spec.shape.type = bodies::Shape<2>::Type::box;
  spec.shape.min = centre.array() - 0.5 * side;
  spec.shape.max = centre.array() + 0.5 * side;
  spec.motion = std::move(motion);
  return spec;
}

}  // namespace

TEST(Coupling, BodyParticlesFollowThePoseExactly) {
  std::vector<bodies::Body<2>> bodies{bodies::make_body(square_body(0.2, Vec<2>(0.3, 0.4), bodies::Fixed{}), 0.02, 0)};
  bodies::Body<2>& body = bodies[0];
  const std::size_t n = body.particle_offsets.size();
  std::vector<std::int64_t> id(n);
  for (std::size_t i = 0; i < n; ++i) id[i] = static_cast<std::int64_t>(n - 1 - i);  // any order
  std::vector<Kind> kind(n, Kind::body);
  std::vector<Vec<2>> position(n), velocity(n);
  body.state = bodies::BodyState<2>{Vec<2>(1.0, -0.5), 0.7, Vec<2>(0.2, -0.1), 3.0};
  bodies::place_body_particles<2>(bodies, id, kind, position, velocity);
  const double c = std::cos(0.7), s = std::sin(0.7);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec<2> x0 = body.particle_offsets[static_cast<std::size_t>(id[i])];
    const Vec<2> expected(1.0 + c * x0.x() - s * x0.y(), -0.5 + s * x0.x() + c * x0.y());
    EXPECT_NEAR((position[i] - expected).norm(), 0.0, 1e-15);
    const Vec<2> r = expected - Vec<2>(1.0, -0.5);
    EXPECT_NEAR((velocity[i] - Vec<2>(0.2 - 3.0 * r.y(), -0.1 + 3.0 * r.x())).norm(), 0.0, 1e-14);
    // Rigid: distances between particles are kept.
    if (i > 0) {
      EXPECT_NEAR((position[i] - position[0]).norm(),
                  (body.particle_offsets[static_cast<std::size_t>(id[i])] -
                   body.particle_offsets[static_cast<std::size_t>(id[0])])
                      .norm(),
                  1e-14);
    }
  }
}

// The load from the pair pass and the body reduction against a brute-force double loop over
// every (body particle, fluid particle) pair: pressure and artificial viscosity.
TEST(Coupling, LoadIsTheSumOfThePairForces) {
  const double dp = 0.02, h = 1.5 * dp;
  std::vector<bodies::Body<2>> bodies{bodies::make_body(square_body(0.2, Vec<2>(0.0, 0.0), bodies::Fixed{}), dp, 0)};
  bodies[0].state.angular_velocity = 2.0;
  ParticleSet<2> p;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  for (const auto& offset : bodies[0].particle_offsets) {
    const Vec<2> x = bodies::point_position(bodies[0].state, offset);
    p.add(x, bodies::point_velocity(bodies[0].state, x), 1000.0 + 5.0 * jitter(random), 1000.0 * dp * dp, Kind::body);
  }
  for (int j = 0; j < 20; ++j)
    for (int i = 0; i < 20; ++i) {
      const Vec<2> x(-0.2 + (i + 0.5) * dp, -0.2 + (j + 0.5) * dp);
      if (x.cwiseAbs().maxCoeff() < 0.11) continue;  // the body
      p.add(x, Vec<2>(jitter(random), jitter(random)), 1000.0 + 10.0 * jitter(random), 1000.0 * dp * dp, Kind::fluid);
    }
  const fluid::TaitEquationOfState eos{1000.0, 20.0, 7.0, 0.0};
  fluid::apply_equation_of_state(eos, p.density, p.pressure, p.sound_speed);
  const kernels::WendlandC2<2> kernel(h);
  NeighbourList<2> neighbours(Vec<2>(-0.3, -0.3), Vec<2>(0.3, 0.3), kernel.support_radius(), 0.25 * h);
  p.permute(neighbours.cell_order(p.position));
  neighbours.build(p.position);
  std::vector<double> density_rate(p.size()), signal(p.size());
  std::vector<Vec<2>> acceleration(p.size());
  const fluid::ArtificialViscosity viscosity{0.1, h};
  const fluid::RatesInput<2> in{p.position,    p.velocity, p.density, p.pressure,
                                p.sound_speed, p.mass,     p.kind,    p.velocity};
  fluid::continuity_and_momentum<2, fluid::NoCorrection>(kernel, viscosity, boundaries::OpenSpace<2>{}, neighbours, in,
                                                         Vec<2>(0.0, -9.81), {density_rate, acceleration, signal});
  bodies::sum_fluid_loads<2>(boundaries::OpenSpace<2>{}, p.id, p.kind, p.position, p.mass, acceleration, bodies);

  Vec<2> force = Vec<2>::Zero();
  double torque = 0.0, scale = 0.0;
  for (std::size_t a = 0; a < p.size(); ++a) {
    if (p.kind[a] != Kind::body) continue;
    for (std::size_t b = 0; b < p.size(); ++b) {
      if (p.kind[b] != Kind::fluid) continue;
      const Vec<2> r_ab = p.position[a] - p.position[b];
      const double r = r_ab.norm();
      if (r >= kernel.support_radius()) continue;
      const Vec<2> grad = kernel_gradient<2>(kernel, r_ab, r);
      const fluid::Pair<2> pair{r_ab,
                                p.velocity[a] - p.velocity[b],
                                grad,
                                r * r,
                                1.0 / (r * r + 0.01 * kernel.h * kernel.h),
                                p.density[a],
                                p.density[b],
                                p.sound_speed[a],
                                p.sound_speed[b],
                                p.mass[b]};
      const double pressure =
          p.pressure[a] / (p.density[a] * p.density[a]) + p.pressure[b] / (p.density[b] * p.density[b]);
      const Vec<2> f = p.mass[a] * (-p.mass[b] * pressure * grad + viscosity.acceleration(pair));
      force += f;
      scale += f.norm();
      torque += p.position[a].x() * f.y() - p.position[a].y() * f.x();  // about the centre (0, 0)
    }
  }
  EXPECT_GT(force.norm(), 1.0);  // a real load: the jittered pressures do not balance
  EXPECT_NEAR((bodies[0].fluid_force - force).norm(), 0.0, 1e-12 * scale);
  EXPECT_NEAR(bodies[0].fluid_torque, torque, 1e-12 * scale * 0.2);
}

// A coupled body pushed through a block of fluid, no gravity, no walls: what the body loses
// the fluid gains, to round-off (predictor-corrector: Bullet gets exactly the half-step load
// the fluid's corrector uses, with the opposite sign).
TEST(Coupling, FluidPlusCoupledBodyConserveMomentum) {
  const auto settings = parse_scene(nlohmann::json::parse(R"({
    "domain": { "min": [-1, -1], "max": [1, 1] },
    "particle_spacing": 0.02,
    "kernel": "wendland_c2", "smoothing_length_ratio": 1.5,
    "gravity": [0, 0],
    "fluid_properties": { "sound_speed": 20 },
    "viscosity": { "model": "artificial", "alpha": 0.1 },
    "time": { "end": 1 },
    "fluid": [ { "box": { "min": [-0.3, -0.3], "max": [0.3, 0.3] } } ],
    "bodies": [ { "name": "plug", "box": { "min": [-0.2, -0.06], "max": [-0.08, 0.06] },
                  "motion": { "type": "coupled", "density": 1200, "velocity": [1.0, 0.2], "angular_velocity": 2 } } ],
    "output": { "directory": "unused", "interval": 1 }
  })"),
                                    "pushed_body");
  Simulation<2> sim(settings);
  const double body_mass = 1200.0 * 0.12 * 0.12;
  auto momentum = [&] {
    return Vec<2>(diagnostics::measure_fluid(sim.particles(), Vec<2>::Zero(), 1000.0).momentum +
                  body_mass * sim.bodies()[0].state.velocity);
  };
  const Vec<2> before = momentum();
  const Vec<2> body_before = body_mass * sim.bodies()[0].state.velocity;
  for (int n = 0; n < 200; ++n) sim.step();
  const Vec<2> body_after = body_mass * sim.bodies()[0].state.velocity;
  EXPECT_GT((body_after - body_before).norm(), 0.1 * body_before.norm());  // the fluid did slow it
  EXPECT_LT((momentum() - before).norm(), 1e-12 * body_before.norm())
      << "before " << before.transpose() << ", after " << momentum().transpose();
}

// The lowest and highest points of a body (the `bottom`, `top` of motion laws and of
// bodies/<name>.csv): exact for a circle, the outline's vertices otherwise.
TEST(Coupling, VerticalExtentOfABody) {
  bodies::BodySpec<2> spec = square_body(0.2, Vec<2>(0.0, 0.0), bodies::Fixed{});
  spec.shape.type = bodies::Shape<2>::Type::circle;
  spec.shape.center = Vec<2>(0.5, 0.365);
  spec.shape.radius = 0.055;
  const auto circle = bodies::make_body(spec, 0.005, 0);  // 69 outline vertices: none at the bottom
  EXPECT_DOUBLE_EQ(circle.vertical_extent(circle.state).first, 0.31);
  EXPECT_DOUBLE_EQ(circle.vertical_extent(circle.state).second, 0.42);
  auto square = bodies::make_body(square_body(0.2, Vec<2>(0.0, 0.0), bodies::Fixed{}), 0.02, 0);
  square.state.orientation = pi / 4.0;  // on its corner
  EXPECT_NEAR(square.vertical_extent(square.state).first, -0.1 * std::sqrt(2.0), 1e-15);
}

// A coupled body must start a spacing clear of walls (contact surfaces lie dp/2 out from both):
// one sitting on the floor is refused with the room it needs; one a spacing up is accepted, and
// so is one on vertical rails that touches the side wall it slides along.
TEST(Coupling, BodyStartingInsideAContactSurfaceIsRefused) {
  auto scene = [](double bottom, double left, const char* constraint) {
    return parse_scene(nlohmann::json::parse(R"({
      "domain": { "min": [0, 0], "max": [1, 1] },
      "particle_spacing": 0.02,
      "fluid_properties": { "sound_speed": 20 },
      "gravity": [0, -9.81],
      "time": { "end": 1 },
      "fluid": [ { "box": { "min": [0.5, 0.0], "max": [1.0, 0.3] } } ],
      "walls": [ { "tank": { "min": [0, 0], "max": [1, 1] } } ],
      "bodies": [ { "name": "block", "box": { "min": [)" +
                                             std::to_string(left) + ", " + std::to_string(bottom) +
                                             R"(], "max": [0.3, 0.4] },
                    "motion": { "type": "coupled", "density": 800, "constraint": )" +
                                             constraint + R"( } } ],
      "output": { "directory": "unused", "interval": 1 }
    })"),
                       "block.json");
  };
  try {
    Simulation<2> sim(scene(0.0, 0.1, "\"none\""));
    FAIL() << "a block on the floor was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("block.json: /bodies/0: body \"block\" starts 0.02 m too close to a wall"),
              std::string::npos)
        << e.what();
  }
  EXPECT_NO_THROW(Simulation<2> sim(scene(0.02, 0.1, "\"none\"")));
  EXPECT_NO_THROW(Simulation<2> sim(scene(0.02, 0.0, "\"vertical\"")));  // on rails along the left wall
}

// The predictor's estimate for a hinged body, from rest at 0.3 rad under its weight and a fluid
// load: the angular acceleration about the hinge is the torque there over the moment of inertia
// about it (parallel axes), tau_p / (I + m d^2); the centre stays on its circle about the pivot.
TEST(Coupling, HingedBodyPredictorTurnsAboutThePivot) {
  const double m = 3.0, I = 0.04, d = 0.2, theta = 0.3, dt = 1e-3, g = 9.81;
  bodies::Coupled<2> c;
  c.mass = m;
  c.inertia = I;
  const Vec<2> pivot(0.5, 1.0);
  c.hinge = bodies::Coupled<2>::Hinge{pivot, 1.0};
  bodies::Body<2> body;
  body.motion = c;
  body.start.centre = pivot + d * Vec<2>(std::sin(theta), -std::cos(theta));
  body.start.orientation = theta;
  body.start.angular_velocity = 0.5;
  body.fluid_force = Vec<2>(4.0, 1.0);
  body.fluid_torque = 0.1;
  const Vec<2> r = body.start.centre - pivot;
  const double torque = 0.1 + r.x() * (1.0 - m * g) - r.y() * 4.0;
  const auto s = bodies::predicted_coupled_state(body, Vec<2>(0.0, -g), dt);
  EXPECT_NEAR(s.angular_velocity, 0.5 + dt * torque / (I + m * d * d), 1e-15);
  EXPECT_NEAR(s.orientation, theta + 0.5 * dt, 1e-15);
  EXPECT_NEAR((s.centre - pivot).norm(), d, 1e-15);
  EXPECT_TRUE(s.centre.isApprox(pivot + bodies::rotation(0.5 * dt) * r, 1e-15));
  EXPECT_TRUE(s.velocity.isApprox(bodies::spin_cross(s.angular_velocity, Vec<2>(s.centre - pivot)), 1e-15));
}

// A body across the side of a periodic space: its particles wrapped into the period (as the
// step wraps them) give the same loads, particle accelerations and leak count as the unwrapped
// particles in open space, because the arms are minimum images.
TEST(Coupling, BodyAcrossAPeriodicSideActsAsUnwrapped) {
  const double dp = 0.02;
  std::vector<bodies::Body<2>> bodies{bodies::make_body(square_body(0.2, Vec<2>(0.5, 0.5), bodies::Fixed{}), dp, 0)};
  bodies::Body<2>& body = bodies[0];
  body.state = bodies::BodyState<2>{Vec<2>(0.96, 0.5), 0.4, Vec<2>(0.2, -0.1), 2.0};
  body.acceleration = Vec<2>(0.3, -0.2);
  body.angular_acceleration = 1.5;
  const boundaries::PeriodicSpace<2> space{Vec<2>(0.0, 0.0), Vec<2>(1.0, 1.0), {true, false}};
  const std::size_t n = body.particle_offsets.size();
  std::vector<std::int64_t> id(n);
  for (std::size_t i = 0; i < n; ++i) id[i] = static_cast<std::int64_t>(i);
  std::vector<Kind> kind(n, Kind::body);
  std::vector<Vec<2>> unwrapped(n), velocity(n), load(n);
  bodies::place_body_particles<2>(bodies, id, kind, unwrapped, velocity);
  std::vector<Vec<2>> wrapped = unwrapped;
  boundaries::wrap_positions<2>(space, Kind::body, kind, wrapped);
  std::size_t moved = 0;
  for (std::size_t i = 0; i < n; ++i) moved += wrapped[i].x() != unwrapped[i].x();
  ASSERT_GT(moved, n / 10);  // a good part of the body lies past the side
  ASSERT_LT(moved, n);

  std::mt19937 random(11);
  std::uniform_real_distribution<double> pick(-1.0, 1.0);
  std::vector<double> mass(n, 0.4);
  for (auto& a : load) a = Vec<2>(pick(random), pick(random));
  auto open_bodies = bodies;
  bodies::sum_fluid_loads<2>(boundaries::OpenSpace<2>{}, id, kind, unwrapped, mass, load, open_bodies);
  bodies::sum_fluid_loads<2>(space, id, kind, wrapped, mass, load, bodies);
  EXPECT_NEAR((bodies[0].fluid_force - open_bodies[0].fluid_force).norm(), 0.0, 1e-12);
  EXPECT_NEAR(bodies[0].fluid_torque, open_bodies[0].fluid_torque, 1e-12 * std::abs(open_bodies[0].fluid_torque));
  EXPECT_GT(std::abs(open_bodies[0].fluid_torque), 1e-3);

  std::vector<Vec<2>> open_acceleration(n), periodic_acceleration(n);
  bodies::body_particle_accelerations<2>(boundaries::OpenSpace<2>{}, bodies, id, kind, unwrapped, open_acceleration);
  bodies::body_particle_accelerations<2>(space, bodies, id, kind, wrapped, periodic_acceleration);
  for (std::size_t i = 0; i < n; ++i) EXPECT_NEAR((periodic_acceleration[i] - open_acceleration[i]).norm(), 0.0, 1e-13);

  // Fluid particles inside the body, on both sides of the period's side, wrapped: all inside.
  std::vector<Vec<2>> fluid;
  for (const Vec<2>& local : {Vec<2>(-0.05, 0.0), Vec<2>(0.05, 0.02), Vec<2>(0.0, -0.05)})
    fluid.push_back(bodies::point_position(body.state, local));
  const std::vector<Kind> fluid_kind(fluid.size(), Kind::fluid);
  boundaries::wrap_positions<2>(space, Kind::fluid, fluid_kind, fluid);
  EXPECT_EQ(bodies::fluid_inside<2>(body, square_body(0.2, Vec<2>(0.5, 0.5), bodies::Fixed{}).shape, fluid, fluid_kind,
                                    0.0, space),
            fluid.size());
}
