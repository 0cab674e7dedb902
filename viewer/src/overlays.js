// What `flightsim view` draws to check a parameter file: the frames of B and of every body, the hinge
// numbers and each leg's stroke range [leg_min, leg_max] along its line. Shown or hidden together.
import {
  ArrowHelper,
  BufferAttribute,
  BufferGeometry,
  CanvasTexture,
  Group,
  LineBasicMaterial,
  LineSegments,
  Sprite,
  SpriteMaterial,
  Vector3,
} from 'three';

const AXIS_COLOURS = [0xe6194b, 0x3cb44b, 0x4363d8];  // x red, y green, z blue
const AXES = [new Vector3(1, 0, 0), new Vector3(0, 1, 0), new Vector3(0, 0, 1)];

function label(text, height, colour = '#ffffff') {
  const canvas = document.createElement('canvas');
  const context = canvas.getContext('2d');
  const font = 'bold 48px sans-serif';
  context.font = font;
  canvas.width = Math.ceil(context.measureText(text).width) + 16;
  canvas.height = 64;
  context.font = font;
  context.fillStyle = 'rgba(0, 0, 0, 0.55)';
  context.fillRect(0, 0, canvas.width, canvas.height);
  context.fillStyle = colour;
  context.textBaseline = 'middle';
  context.fillText(text, 8, 34);
  const sprite = new Sprite(new SpriteMaterial({ map: new CanvasTexture(canvas), depthTest: false }));
  sprite.scale.set((height * canvas.width) / canvas.height, height, 1);
  sprite.renderOrder = 10;
  return sprite;
}

function triad(length, name) {
  const group = new Group();
  AXES.forEach((axis, i) => group.add(new ArrowHelper(axis, new Vector3(), length, AXIS_COLOURS[i], 0.2 * length, 0.1 * length)));
  const tag = label(name, 0.06 * length * 2.5);
  tag.position.set(0, 0, -0.15 * length);
  group.add(tag);
  return group;
}

export class Overlays {
  constructor(data, machine, scene) {
    this.data = data;
    this.machine = machine;
    this.group = new Group();
    scene.add(this.group);
    const size = machine.size;
    this.group.add(triad(0.45 * size, 'B'));
    const names = { platform: 'P' };
    // One triad per body, riding on it.
    this.bodyTriads = data.bodies.map((body, k) => {
      const t = triad((0.3 - 0.04 * k) * size, names[body.kind] ?? body.name.replace(' ring', ''));
      this.group.add(t);
      return t;
    });
    const textHeight = 0.07 * size;
    machine.base.forEach((b, i) => {
      const tag = label(`b${i + 1}`, textHeight, '#ffd166');
      tag.position.set(b.x * 1.12, b.y * 1.12, b.z + 0.05 * size);
      this.group.add(tag);
    });
    this.topTags = machine.legs.map((_, i) => {
      const tag = label(`a${i + 1}`, textHeight, '#06d6a0');
      this.group.add(tag);
      return tag;
    });
    this.strokes = null;
    if (data.limits) {
      // Per leg one segment from leg_min to leg_max along the leg line and a tick at each end.
      const geometry = new BufferGeometry();
      geometry.setAttribute('position', new BufferAttribute(new Float32Array(6 * 6 * 3), 3));
      this.strokes = new LineSegments(geometry, new LineBasicMaterial({ color: 0xff8800, depthTest: false }));
      this.strokes.renderOrder = 9;
      this.group.add(this.strokes);
      this.limitTags = [label(`leg_min ${data.limits.leg_min} m`, 0.8 * textHeight, '#ff8800'),
        label(`leg_max ${data.limits.leg_max} m`, 0.8 * textHeight, '#ff8800')];
      this.limitTags.forEach((tag) => this.group.add(tag));
    }
  }

  set visible(on) {
    this.group.visible = on;
  }

  get visible() {
    return this.group.visible;
  }

  show() {
    this.machine.bodies.forEach((body, k) => {
      this.bodyTriads[k].position.copy(body.position);
      this.bodyTriads[k].quaternion.copy(body.quaternion);
    });
    this.machine.legs.forEach((leg, i) => {
      const outward = new Vector3(leg.to.x, leg.to.y, 0).normalize().multiplyScalar(0.08 * this.machine.size);
      this.topTags[i].position.copy(leg.to).add(outward);
    });
    if (!this.strokes) return;
    const positions = this.strokes.geometry.attributes.position;
    const { leg_min: min, leg_max: max } = this.data.limits;
    const tick = 0.03 * this.machine.size;
    this.machine.legs.forEach((leg, i) => {
      const u = new Vector3().subVectors(leg.to, leg.from).normalize();
      const side = new Vector3().crossVectors(u, AXES[2]).normalize().multiplyScalar(tick);
      const a = leg.from.clone().addScaledVector(u, min);
      const b = leg.from.clone().addScaledVector(u, max);
      const ends = [a, b, a.clone().sub(side), a.clone().add(side), b.clone().sub(side), b.clone().add(side)];
      ends.forEach((p, j) => positions.setXYZ(6 * i + j, p.x, p.y, p.z));
      if (i === 0) {
        this.limitTags[0].position.copy(a).addScaledVector(side, 4);
        this.limitTags[1].position.copy(b).addScaledVector(side, 4);
      }
    });
    positions.needsUpdate = true;
    this.strokes.geometry.computeBoundingSphere();
  }
}
