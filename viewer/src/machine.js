// The machine in the scene: base, six legs, platform, rings and cabin, placed each frame at the poses
// the C++ side computed. Nothing here computes kinematics: the legs join the given hinge points.
import {
  CylinderGeometry,
  ExtrudeGeometry,
  Group,
  Matrix4,
  Mesh,
  MeshStandardMaterial,
  Quaternion,
  Shape,
  SphereGeometry,
  TorusGeometry,
  BoxGeometry,
  Vector3,
} from 'three';

const UP = new Vector3(0, 1, 0);  // CylinderGeometry's axis
const RING_COLOURS = ['#7f9cc0', '#c9a86a', '#b07aa1'];

// A flat plate through the given points (z = 0 of its frame), `thickness` below that plane.
function plate(points, thickness, material) {
  const shape = new Shape(points.map((p) => ({ x: p.x, y: p.y })));
  const geometry = new ExtrudeGeometry(shape, { depth: thickness, bevelEnabled: false });
  geometry.translate(0, 0, -thickness);
  return new Mesh(geometry, material);
}

// A unit cylinder along +y from its base, to be stretched between two points.
function strut(radius, material) {
  const geometry = new CylinderGeometry(radius, radius, 1, 16);
  geometry.translate(0, 0.5, 0);
  return new Mesh(geometry, material);
}

function placeStrut(mesh, from, direction, length) {
  mesh.position.copy(from);
  mesh.quaternion.setFromUnitVectors(UP, direction);
  mesh.scale.set(1, Math.max(length, 1e-9), 1);
}

// A ring: its torus in the plane of its joint axis and `across` (both unit, in its own frame), a pair of
// bearing pins on the joint axis.
function ringBody(body, tube, colour) {
  const group = new Group();
  const material = new MeshStandardMaterial({ color: colour, metalness: 0.4, roughness: 0.45 });
  const torus = new Mesh(new TorusGeometry(body.radius, tube, 16, 96), material);
  const axis = new Vector3(...body.joint_axis);
  const across = new Vector3(...body.across);
  // TorusGeometry lies in its x-y plane: x along the joint axis, y across.
  torus.quaternion.setFromRotationMatrix(new Matrix4().makeBasis(axis, across, new Vector3().crossVectors(axis, across)));
  group.add(torus);
  const pinMaterial = new MeshStandardMaterial({ color: '#dddddd', metalness: 0.7, roughness: 0.3 });
  for (const side of [-1, 1]) {
    const pin = strut(tube * 0.6, pinMaterial);
    const direction = axis.clone().multiplyScalar(side);
    placeStrut(pin, direction.clone().multiplyScalar(body.radius - tube), direction, 3 * tube);
    group.add(pin);
  }
  return group;
}

export class Machine {
  constructor(data, scene) {
    this.data = data;
    const size = Math.max(...data.baseHinges.map((b) => Math.hypot(b.x, b.y)));
    this.size = size;
    this.base = data.baseHinges.map((b) => new Vector3(b.x, b.y, b.z));
    const steel = new MeshStandardMaterial({ color: '#8a8f98', metalness: 0.5, roughness: 0.5 });
    scene.add(plate(data.baseHinges, 0.04 * size, steel));

    this.bodies = data.bodies.map((body, k) => {
      let group;
      if (body.kind === 'platform') {
        group = new Group();
        const material = new MeshStandardMaterial({ color: '#b8bcc4', metalness: 0.3, roughness: 0.6 });
        group.add(plate(data.platformHingesLocal, 0.03 * size, material));
      } else {
        group = ringBody(body, 0.025 * size, RING_COLOURS[(k - 1) % RING_COLOURS.length]);
      }
      scene.add(group);
      return group;
    });
    this.addCabin(data);

    const housing = new MeshStandardMaterial({ color: '#3a3f47', metalness: 0.6, roughness: 0.4 });
    const joint = new MeshStandardMaterial({ color: '#e0e0e0', metalness: 0.6, roughness: 0.3 });
    // The cylinder is as long as half the shortest leg, so that it never reaches the platform.
    this.housingLength = 0.5 * (data.limits ? data.limits.leg_min : Math.min(...data.legLengths(0)));
    this.legs = this.base.map((b) => {
      const rod = strut(0.012 * size, new MeshStandardMaterial({ color: '#ffffff', metalness: 0.2, roughness: 0.5 }));
      const cylinder = strut(0.022 * size, housing);
      const lower = new Mesh(new SphereGeometry(0.03 * size, 16, 12), joint);
      lower.position.copy(b);
      const upper = new Mesh(new SphereGeometry(0.025 * size, 16, 12), joint);
      scene.add(rod, cylinder, lower, upper);
      return { rod, cylinder, upper, from: b, to: new Vector3() };
    });
  }

  // The cabin rides in the inner ring: a translucent box of half the inner ring's radius.
  addCabin(data) {
    const innermost = data.bodies.length - 1;
    if (data.bodies[innermost].kind !== 'ring') return;
    const r = data.bodies[innermost].radius;
    const material = new MeshStandardMaterial({ color: '#f2f2f2', transparent: true, opacity: 0.55 });
    const cabin = new Mesh(new BoxGeometry(0.9 * r, 0.7 * r, 0.7 * r), material);
    this.bodies[innermost].add(cabin);
  }

  // Places every body and leg at frame `frame`; `colourOf(leg)` colours the rods.
  show(frame, colourOf) {
    this.bodies.forEach((group, k) => {
      const p = this.data.bodyPosition(frame, k);
      const q = this.data.bodyQuaternion(frame, k);
      group.position.set(p[0], p[1], p[2]);
      group.quaternion.set(q[0], q[1], q[2], q[3]);
    });
    const direction = new Vector3();
    this.legs.forEach((leg, i) => {
      const top = this.data.platformHinge(frame, i);
      leg.to.set(top[0], top[1], top[2]);
      const length = direction.subVectors(leg.to, leg.from).length();
      direction.divideScalar(length);
      placeStrut(leg.rod, leg.from, direction, length);
      placeStrut(leg.cylinder, leg.from, direction, Math.min(this.housingLength, length));
      leg.upper.position.copy(leg.to);
      leg.rod.material.color.copy(colourOf(i));
    });
  }

  // The lengths of the legs as drawn (distance between the drawn hinge points), m.
  drawnLegLengths() {
    return this.legs.map((leg) => leg.to.distanceTo(leg.from));
  }

  platformPosition() {
    const p = this.bodies[0].position;
    return [p.x, p.y, p.z];
  }
}
