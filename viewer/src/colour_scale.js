// Colour scales of the legs (force, stroke margin) and their legend.
import { Color } from 'three';

// Viridis, sampled at five stops: perceptually even, readable on a dark background, colour-blind safe.
const VIRIDIS = ['#440154', '#3b528b', '#21918c', '#5ec962', '#fde725'];
// Stroke margin: red at a limit, through amber, to green at mid-stroke.
const MARGIN = ['#d7191c', '#fdae61', '#a6d96a', '#1a9641'];

function interpolate(stops, fraction) {
  const f = Math.min(1, Math.max(0, fraction)) * (stops.length - 1);
  const i = Math.min(stops.length - 2, Math.floor(f));
  return new Color(stops[i]).lerp(new Color(stops[i + 1]), f - i);
}

function range(values) {
  let min = Infinity;
  let max = -Infinity;
  for (const v of values) {
    if (Number.isFinite(v)) {
      min = Math.min(min, v);
      max = Math.max(max, v);
    }
  }
  if (min > max) return { min: 0, max: 1, none: true };  // no numbers (a file without masses)
  if (!(max > min)) return { min: min - 1, max: max + 1 };  // a constant force: any span shows it
  return { min, max };
}

// The scales this run offers: force always, stroke margin with limits.
export function legScales(data) {
  const forces = range(data.allForces);
  const scales = {
    force: {
      label: 'leg force F',
      unit: 'N',
      min: forces.min,
      max: forces.max,
      values: data.legForces,
      colour: (v) => (Number.isFinite(v) ? interpolate(VIRIDIS, (v - forces.min) / (forces.max - forces.min)) : new Color('#b0b0b0')),
      stops: forces.none ? ['#b0b0b0', '#b0b0b0'] : VIRIDIS,
      none: forces.none,
      format: (v) => `${v.toFixed(0)} N`,
    },
  };
  if (data.strokeMargins) {
    const half = (data.limits.leg_max - data.limits.leg_min) / 2;
    scales.margin = {
      label: 'stroke margin min(L − leg_min, leg_max − L)',
      unit: 'm',
      min: 0,
      max: half,
      values: data.strokeMargins,
      colour: (v) => (v < 0 ? new Color('#ff00ff') : interpolate(MARGIN, v / half)),
      stops: MARGIN,
      format: (v) => `${(1000 * v).toFixed(1)} mm`,
    };
  }
  return scales;
}

export function drawLegend(element, scale) {
  const gradient = scale.stops.map((c, i) => `${c} ${(100 * i) / (scale.stops.length - 1)}%`).join(', ');
  element.innerHTML = '';
  const title = document.createElement('div');
  title.textContent = `legs coloured by ${scale.label}`;
  const bar = document.createElement('div');
  bar.className = 'legend-bar';
  bar.style.background = `linear-gradient(to right, ${gradient})`;
  const ticks = document.createElement('div');
  ticks.className = 'legend-ticks';
  for (const v of [scale.min, (scale.min + scale.max) / 2, scale.max]) {
    const tick = document.createElement('span');
    tick.textContent = scale.format(v);
    ticks.appendChild(tick);
  }
  if (scale.none) {
    title.textContent = 'no leg forces: the parameter file has no masses (kinematics only)';
    element.append(title);
    return;
  }
  element.append(title, bar, ticks);
  if (scale.unit === 'm') {
    const note = document.createElement('div');
    note.className = 'legend-note';
    note.textContent = 'magenta: outside the limits';
    element.appendChild(note);
  }
}
