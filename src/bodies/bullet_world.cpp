// The adapter to Bullet: the only file that sees bt* types.
#include "impulse/bodies/bullet_world.hpp"

#include <BulletCollision/CollisionDispatch/btInternalEdgeUtility.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>

namespace impulse::bodies {

namespace {

constexpr double half_depth = 0.5;  // 2D bodies and walls are 1 m deep

template <int Dim>
btVector3 bt(const Vec<Dim>& v) {
  if constexpr (Dim == 2)
    return btVector3(v.x(), v.y(), 0.0);
  else
    return btVector3(v.x(), v.y(), v.z());
}

// A spin as Bullet's angular vector: about z in 2D.
inline btVector3 bt_spin(double omega) { return btVector3(0.0, 0.0, omega); }
inline btVector3 bt_spin(const Vec<3>& omega) { return bt<3>(omega); }

template <int Dim>
Vec<Dim> from_bt(const btVector3& v) {
  Vec<Dim> out;
  for (int d = 0; d < Dim; ++d) out[d] = v[d];
  return out;
}

inline btQuaternion bt_rotation(double angle) { return btQuaternion(btVector3(0.0, 0.0, 1.0), angle); }
inline btQuaternion bt_rotation(const Eigen::Quaterniond& q) { return btQuaternion(q.x(), q.y(), q.z(), q.w()); }

template <int Dim>
btTransform pose(const BodyState<Dim>& s) {
  btTransform t;
  t.setIdentity();
  t.setOrigin(bt<Dim>(s.centre));
  t.setRotation(bt_rotation(s.orientation));
  return t;
}

// Half sizes of a box as Bullet's: 2D prisms are half_depth deep.
template <int Dim>
btVector3 half_extents(const Vec<Dim>& half) {
  btVector3 out = bt<Dim>(half);
  if constexpr (Dim == 2) out.setZ(half_depth);
  return out;
}

// A box of these half sizes, its collision margin kept inside it.
template <int Dim>
std::unique_ptr<btBoxShape> box_shape(const Vec<Dim>& half, double margin) {
  auto box = std::make_unique<btBoxShape>(half_extents<Dim>(half));
  box->setMargin(std::min(margin, 0.5 * half.minCoeff()));
  return box;
}

// The collision shape of a body, centred on its centroid, `offset` out from its surface.
std::unique_ptr<btCollisionShape> collision_shape(const Shape<2>& shape, double margin, double offset) {
  const Vec<2> c = centroid(shape);
  switch (shape.type) {
    case Shape<2>::Type::box:
      return box_shape<2>((0.5 * (shape.max - shape.min)).array() + offset, margin);
    case Shape<2>::Type::circle: {
      const double radius = shape.radius + offset;
      auto cylinder = std::make_unique<btCylinderShapeZ>(btVector3(radius, radius, half_depth));
      cylinder->setMargin(std::min(margin, 0.5 * radius));
      return cylinder;
    }
    case Shape<2>::Type::polygon: {
      auto hull = std::make_unique<btConvexHullShape>();
      for (const auto& v : shape.vertices)
        for (double z : {-half_depth, half_depth}) hull->addPoint(btVector3(v.x() - c.x(), v.y() - c.y(), z), false);
      hull->recalcLocalAabb();
      hull->setMargin(std::max(margin, offset));
      return hull;
    }
  }
  return nullptr;
}

std::unique_ptr<btCollisionShape> collision_shape(const Shape<3>& shape, double margin, double offset) {
  switch (shape.type) {
    case Shape<3>::Type::box:
      return box_shape<3>((0.5 * (shape.max - shape.min)).array() + offset, margin);
    case Shape<3>::Type::sphere:  // Bullet's sphere is all margin: its radius
      return std::make_unique<btSphereShape>(shape.radius + offset);
    case Shape<3>::Type::cylinder: {
      const double radius = shape.radius + offset, half_length = 0.5 * shape.length + offset;
      auto cylinder = std::make_unique<btCylinderShapeZ>(btVector3(radius, radius, half_length));
      cylinder->setMargin(std::min(margin, 0.5 * std::min(radius, half_length)));
      return cylinder;
    }
    case Shape<3>::Type::mesh: {  // its convex hull, rounded out by the offset as a 2D polygon's
      const Vec<3> c = centroid(shape);
      auto hull = std::make_unique<btConvexHullShape>();
      for (const auto& v : shape.surface->mesh().vertices) hull->addPoint(bt<3>(Vec<3>(v - c)), false);
      hull->recalcLocalAabb();
      hull->setMargin(std::max(margin, offset));
      return hull;
    }
  }
  return nullptr;
}

// Whether the object is a static triangle mesh (an STL wall).
bool is_mesh(const btCollisionObjectWrapper* w) {
  return w->getCollisionObject()->getCollisionShape()->getShapeType() == TRIANGLE_MESH_SHAPE_PROXYTYPE;
}

// Whether a contact's normal impulse can move an object: a dynamic body with some of the normal
// along a direction it may move in, or some of the normal's torque about an axis it may turn about.
bool moved_by(const btCollisionObject* object, const btVector3& at, const btVector3& normal) {
  const btRigidBody* body = btRigidBody::upcast(object);
  if (body == nullptr || body->getInvMass() == 0.0) return false;
  const btVector3 arm = at - body->getCenterOfMassPosition();
  return (normal * body->getLinearFactor()).length() > 1e-9 ||
         (arm.cross(normal) * body->getAngularFactor()).length() > 1e-9 * arm.length();
}

// Bullet's contact callback (one per process). A contact with a static triangle mesh takes the
// normal its internal-edge map gives. A contact whose normal impulse can move neither object (a
// body held to the x-y plane against a side wall it spans) carries no friction: Bullet sizes the
// normal impulse as if the body could give way along the normal, so the pair would press ever
// harder and its friction hold the body in the directions it is free to move in.
bool adjust_contact(btManifoldPoint& point, const btCollisionObjectWrapper* a, int part_a, int index_a,
                    const btCollisionObjectWrapper* b, int part_b, int index_b) {
  if (is_mesh(a))
    btAdjustInternalEdgeContacts(point, a, b, part_a, index_a);
  else if (is_mesh(b))
    btAdjustInternalEdgeContacts(point, b, a, part_b, index_b);
  if (!moved_by(a->getCollisionObject(), point.getPositionWorldOnA(), point.m_normalWorldOnB) &&
      !moved_by(b->getCollisionObject(), point.getPositionWorldOnB(), point.m_normalWorldOnB))
    point.m_combinedFriction = 0.0;
  return true;
}

// Bullet's local inertia: the principal moments (2D: I_zz on every axis; only z turns).
inline btVector3 bt_inertia(double inertia) { return btVector3(inertia, inertia, inertia); }
inline btVector3 bt_inertia(const Vec<3>& moments) { return bt<3>(moments); }

}  // namespace

template <int Dim>
struct BulletWorld<Dim>::Impl {
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &configuration};
  std::vector<std::unique_ptr<btTriangleInfoMap>> edge_maps;
  std::vector<std::unique_ptr<btTriangleMesh>> meshes;  // the static meshes' triangles, under their shapes
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btMotionState>> motion_states;
  std::vector<std::unique_ptr<btRigidBody>> fixed;
  std::vector<std::unique_ptr<btRigidBody>> bodies;
  std::vector<std::unique_ptr<btTypedConstraint>> constraints;  // sliders
  std::vector<btVector3> slide;                                 // a slider's direction per body; zero without one
  std::vector<btVector3> hinge_pivot, hinge_axis;               // a hinge's, per body; a zero axis without one
  std::vector<double> angle;  // 2D, unwrapped (Bullet's rotation only knows it modulo 2 pi)
  double margin = 0.0;
  double offset = 0.0;

  // A body to this pose and these velocities, its pending loads cleared.
  void place(int index, const btTransform& t, const btVector3& linear, const btVector3& angular, double unwrapped) {
    btRigidBody& b = *bodies[static_cast<std::size_t>(index)];
    b.setWorldTransform(t);
    b.setInterpolationWorldTransform(t);
    b.getMotionState()->setWorldTransform(t);
    b.setLinearVelocity(linear);
    b.setAngularVelocity(angular);
    b.setInterpolationLinearVelocity(linear);
    b.setInterpolationAngularVelocity(angular);
    b.clearForces();
    angle[static_cast<std::size_t>(index)] = unwrapped;
  }

  ~Impl() {
    // The world refers to its objects: take them out before they are destroyed.
    for (auto& c : constraints) world.removeConstraint(c.get());
    for (auto& b : bodies) world.removeRigidBody(b.get());
    for (auto& b : fixed) world.removeRigidBody(b.get());
  }
};

template <int Dim>
BulletWorld<Dim>::BulletWorld(const Vec<Dim>& gravity, double margin, double contact_offset)
    : impl_(std::make_unique<Impl>()) {
  impl_->world.setGravity(bt<Dim>(gravity));
  gContactAddedCallback = adjust_contact;
  impl_->margin = margin;
  impl_->offset = contact_offset;
}

template <int Dim>
BulletWorld<Dim>::~BulletWorld() = default;

template <int Dim>
void BulletWorld<Dim>::add_static_box(const Vec<Dim>& centre, double angle, const Vec<Dim>& half_size_geometric) {
  auto shape = box_shape<Dim>(half_size_geometric.array() + impl_->offset, impl_->margin);
  btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, shape.get());
  info.m_startWorldTransform.setIdentity();
  info.m_startWorldTransform.setOrigin(bt<Dim>(centre));
  info.m_startWorldTransform.setRotation(bt_rotation(angle));
  info.m_friction = 1.0;
  info.m_restitution = 0.0;
  auto body = std::make_unique<btRigidBody>(info);
  impl_->world.addRigidBody(body.get());
  impl_->shapes.push_back(std::move(shape));
  impl_->fixed.push_back(std::move(body));
}

template <int Dim>
void BulletWorld<Dim>::add_static_mesh(const SurfaceMesh& mesh) {
  // Bullet's triangles collide well with a margin as small as the collision margin, and badly
  // with one as large as the contact offset (docs/validation.md, "Walls from STL files"): the
  // mesh moves out by the rest of the offset, and the triangles keep the small margin.
  const SurfaceMesh moved = geometry::offset_mesh(mesh, std::max(0.0, impl_->offset - impl_->margin));
  auto triangles = std::make_unique<btTriangleMesh>();
  for (const auto& t : moved.triangles)
    triangles->addTriangle(bt<3>(moved.vertices[static_cast<std::size_t>(t[0])]),
                           bt<3>(moved.vertices[static_cast<std::size_t>(t[1])]),
                           bt<3>(moved.vertices[static_cast<std::size_t>(t[2])]));
  auto shape = std::make_unique<btBvhTriangleMeshShape>(triangles.get(), true);
  shape->setMargin(std::min(impl_->margin, impl_->offset));
  // Contacts at the edges between triangles of one flat face take the face's normal, so a body
  // sliding over an edge is not kicked (Bullet's internal-edge utility).
  auto edges = std::make_unique<btTriangleInfoMap>();
  btGenerateInternalEdgeInfo(shape.get(), edges.get());
  btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, shape.get());
  info.m_startWorldTransform.setIdentity();
  info.m_friction = 1.0;
  info.m_restitution = 0.0;
  auto body = std::make_unique<btRigidBody>(info);
  impl_->world.addRigidBody(body.get());
  impl_->edge_maps.push_back(std::move(edges));
  impl_->meshes.push_back(std::move(triangles));
  impl_->shapes.push_back(std::move(shape));
  impl_->fixed.push_back(std::move(body));
}

template <int Dim>
int BulletWorld<Dim>::add_body(const Shape<Dim>& shape, const BodyState<Dim>& state, const Coupled<Dim>& properties) {
  std::unique_ptr<btCollisionShape> collision = collision_shape(shape, impl_->margin, impl_->offset);
  auto motion_state = std::make_unique<btDefaultMotionState>(pose(state));
  btRigidBody::btRigidBodyConstructionInfo info(properties.mass, motion_state.get(), collision.get(),
                                                bt_inertia(properties.inertia));
  info.m_friction = properties.friction;
  info.m_restitution = 0.0;
  info.m_linearDamping = info.m_angularDamping = 0.0;
  auto body = std::make_unique<btRigidBody>(info);
  body->setLinearFactor(bt<Dim>(properties.linear_factor()));
  body->setAngularFactor(bt_spin(properties.angular_factor()));
  body->setActivationState(DISABLE_DEACTIVATION);  // a resting body must still feel the fluid
  // Every contact has a body on one side (static objects do not collide), so the flag on the
  // bodies brings every contact, the static meshes' too, to adjust_contact.
  body->setCollisionFlags(body->getCollisionFlags() | btCollisionObject::CF_CUSTOM_MATERIAL_CALLBACK);
  body->setLinearVelocity(bt<Dim>(state.velocity));
  body->setAngularVelocity(bt_spin(state.angular_velocity));
  impl_->world.addRigidBody(body.get());
  impl_->slide.push_back(btVector3(0.0, 0.0, 0.0));
  if (const auto& d = properties.slide_direction) {
    // A six-degree-of-freedom joint to the world whose x axis is the direction: x free, the
    // other two translations and every rotation locked.
    const btVector3 x = bt<Dim>(*d).normalized();
    btVector3 y, z;
    btPlaneSpace1(x, y, z);
    const btMatrix3x3 world_axes(x.x(), y.x(), z.x(), x.y(), y.y(), z.y(), x.z(), y.z(), z.z());
    btTransform frame;  // in the body's frame at its start pose
    frame.setIdentity();
    frame.setBasis(body->getWorldTransform().getBasis().transpose() * world_axes);
    auto joint = std::make_unique<btGeneric6DofConstraint>(*body, frame, true);
    joint->setLinearLowerLimit(btVector3(1.0, 0.0, 0.0));  // lower > upper: free
    joint->setLinearUpperLimit(btVector3(-1.0, 0.0, 0.0));
    joint->setAngularLowerLimit(btVector3(0.0, 0.0, 0.0));
    joint->setAngularUpperLimit(btVector3(0.0, 0.0, 0.0));
    impl_->world.addConstraint(joint.get(), true);
    impl_->constraints.push_back(std::move(joint));
    impl_->slide.back() = x;
  }
  impl_->hinge_pivot.push_back(btVector3(0.0, 0.0, 0.0));
  impl_->hinge_axis.push_back(btVector3(0.0, 0.0, 0.0));
  if (const auto& h = properties.hinge) {
    // A hinge to the world: the pivot and the axis in the body's frame at its start pose.
    const btTransform& start = body->getWorldTransform();
    const btVector3 pivot = bt<Dim>(h->pivot), axis = bt_spin(h->axis).normalized();
    auto joint =
        std::make_unique<btHingeConstraint>(*body, start.inverse() * pivot, start.getBasis().transpose() * axis, false);
    impl_->world.addConstraint(joint.get(), true);
    impl_->constraints.push_back(std::move(joint));
    impl_->hinge_pivot.back() = pivot;
    impl_->hinge_axis.back() = axis;
  }
  impl_->shapes.push_back(std::move(collision));
  impl_->motion_states.push_back(std::move(motion_state));
  impl_->bodies.push_back(std::move(body));
  if constexpr (Dim == 2)
    impl_->angle.push_back(state.orientation);
  else
    impl_->angle.push_back(0.0);
  return static_cast<int>(impl_->bodies.size()) - 1;
}

template <int Dim>
void BulletWorld<Dim>::apply_load(int body, const Vec<Dim>& force, const Spin<Dim>& torque) {
  btRigidBody& b = *impl_->bodies[static_cast<std::size_t>(body)];
  b.applyCentralForce(bt<Dim>(force));
  b.applyTorque(bt_spin(torque));
}

template <int Dim>
double BulletWorld<Dim>::deepest_overlap(int body) {
  impl_->world.performDiscreteCollisionDetection();
  const btRigidBody* target = impl_->bodies[static_cast<std::size_t>(body)].get();
  const btVector3 free_directions = target->getLinearFactor();
  const btVector3& slide = impl_->slide[static_cast<std::size_t>(body)];
  const btVector3& pivot = impl_->hinge_pivot[static_cast<std::size_t>(body)];
  const btVector3& axis = impl_->hinge_axis[static_cast<std::size_t>(body)];
  btDispatcher& dispatcher = *impl_->world.getDispatcher();
  double deepest = 0.0;
  for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
    const btPersistentManifold& manifold = *dispatcher.getManifoldByIndexInternal(m);
    if (manifold.getBody0() != target && manifold.getBody1() != target) continue;
    for (int p = 0; p < manifold.getNumContacts(); ++p) {
      const btManifoldPoint& point = manifold.getContactPoint(p);
      // Only the part along a direction the body may move in: a box on vertical rails may
      // touch the wall it slides along; a hinged body's point moves across the hinge's axis.
      double along_free = slide.isZero() ? (point.m_normalWorldOnB * free_directions).length()
                                         : std::abs(point.m_normalWorldOnB.dot(slide));
      if (!axis.isZero()) {
        const btVector3 at = manifold.getBody0() == target ? point.getPositionWorldOnA() : point.getPositionWorldOnB();
        const btVector3 moves = axis.cross(at - pivot);
        along_free = moves.length() > 0.0 ? std::abs(point.m_normalWorldOnB.dot(moves.normalized())) : 0.0;
      }
      deepest = std::max(deepest, -static_cast<double>(point.getDistance()) * along_free);
    }
  }
  return deepest;
}

template <int Dim>
void BulletWorld<Dim>::step(double dt) {
  impl_->world.stepSimulation(dt, 0);  // no sub-steps: exactly one step of dt; loads are cleared after it
  if constexpr (Dim == 2)
    for (std::size_t i = 0; i < impl_->bodies.size(); ++i) {
      const btMatrix3x3& R = impl_->bodies[i]->getWorldTransform().getBasis();
      const double wrapped = std::atan2(R[1][0], R[0][0]);
      impl_->angle[i] += std::remainder(wrapped - impl_->angle[i], 2.0 * pi);
    }
}

template <int Dim>
BodyState<Dim> BulletWorld<Dim>::state(int body) const {
  const btRigidBody& b = *impl_->bodies[static_cast<std::size_t>(body)];
  BodyState<Dim> s;
  s.centre = from_bt<Dim>(b.getWorldTransform().getOrigin());
  s.velocity = from_bt<Dim>(b.getLinearVelocity());
  if constexpr (Dim == 2) {
    s.orientation = impl_->angle[static_cast<std::size_t>(body)];
    s.angular_velocity = b.getAngularVelocity().z();
  } else {
    const btQuaternion q = b.getWorldTransform().getRotation();
    s.orientation = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z());
    s.angular_velocity = from_bt<3>(b.getAngularVelocity());
  }
  return s;
}

template <int Dim>
std::vector<double> BulletWorld<Dim>::raw_state(int body) const {
  const btRigidBody& b = *impl_->bodies[static_cast<std::size_t>(body)];
  const btTransform& t = b.getWorldTransform();
  std::vector<double> raw;
  for (int k = 0; k < 3; ++k) raw.push_back(t.getOrigin()[k]);
  for (int row = 0; row < 3; ++row)
    for (int k = 0; k < 3; ++k) raw.push_back(t.getBasis()[row][k]);
  for (int k = 0; k < 3; ++k) raw.push_back(b.getLinearVelocity()[k]);
  for (int k = 0; k < 3; ++k) raw.push_back(b.getAngularVelocity()[k]);
  raw.push_back(impl_->angle[static_cast<std::size_t>(body)]);
  return raw;
}

template <int Dim>
void BulletWorld<Dim>::set_raw_state(int body, std::span<const double> raw) {
  const btMatrix3x3 basis(raw[3], raw[4], raw[5], raw[6], raw[7], raw[8], raw[9], raw[10], raw[11]);
  impl_->place(body, btTransform(basis, btVector3(raw[0], raw[1], raw[2])), btVector3(raw[12], raw[13], raw[14]),
               btVector3(raw[15], raw[16], raw[17]), raw[18]);
}

template <int Dim>
void BulletWorld<Dim>::set_state(int body, const BodyState<Dim>& s) {
  double unwrapped = 0.0;
  if constexpr (Dim == 2) unwrapped = s.orientation;
  impl_->place(body, pose(s), bt<Dim>(s.velocity), bt_spin(s.angular_velocity), unwrapped);
}

template class BulletWorld<2>;
template class BulletWorld<3>;

template <int Dim>
std::vector<WallSlab<Dim>> tank_slabs(const Vec<Dim>& lo, const Vec<Dim>& hi, double T,
                                      const std::array<bool, Dim>& periodic) {
  // The floor reaches under the side walls; each side wall from the floor's bottom to the top.
  Vec<Dim> centre = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
  for (int d = 0; d < Dim; ++d) half[d] += periodic[d] ? hi[d] - lo[d] : T;
  centre.y() = lo.y() - 0.5 * T;
  half.y() = 0.5 * T;
  std::vector<WallSlab<Dim>> slabs{{centre, 0.0, half}};
  const double height = hi.y() - lo.y() + T;
  for (int d = 0; d < Dim; ++d) {
    if (d == 1 || periodic[d]) continue;
    for (const double side : {-1.0, 1.0}) {
      Vec<Dim> c = 0.5 * (lo + hi), h = 0.5 * (hi - lo);
      c.y() = lo.y() - T + 0.5 * height;
      h.y() = 0.5 * height;
      c[d] = side < 0.0 ? lo[d] - 0.5 * T : hi[d] + 0.5 * T;
      h[d] = 0.5 * T;
      slabs.push_back({c, 0.0, h});
    }
  }
  return slabs;
}

template std::vector<WallSlab<2>> tank_slabs<2>(const Vec<2>&, const Vec<2>&, double, const std::array<bool, 2>&);
template std::vector<WallSlab<3>> tank_slabs<3>(const Vec<3>&, const Vec<3>&, double, const std::array<bool, 3>&);

std::vector<WallSlab<2>> polyline_slabs(const std::vector<Vec<2>>& polyline, bool solid_on_right, double T) {
  std::vector<WallSlab<2>> slabs;
  for (std::size_t k = 0; k + 1 < polyline.size(); ++k) {
    const Vec<2> a = polyline[k], b = polyline[k + 1];
    const double length = (b - a).norm();
    if (length == 0.0) continue;
    const Vec<2> t = (b - a) / length;
    const Vec<2> right(t.y(), -t.x());
    const Vec<2> outward = solid_on_right ? right : Vec<2>(-right);
    slabs.push_back({0.5 * (a + b) + 0.5 * T * outward, std::atan2(t.y(), t.x()), Vec<2>(0.5 * length, 0.5 * T)});
  }
  return slabs;
}

}  // namespace impulse::bodies
