// The page: reads the run's data, builds the scene and the controls, replays. window.flightsimView
// exposes what is drawn, for the browser test (viewer/test/browser_test.mjs).
import {
  AmbientLight,
  Color,
  DirectionalLight,
  GridHelper,
  HemisphereLight,
  PerspectiveCamera,
  Scene,
  Vector3,
  WebGLRenderer,
} from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

import { drawLegend, legScales } from './colour_scale.js';
import { ForcePlot, LEG_COLOURS } from './force_plot.js';
import { Machine } from './machine.js';
import { Overlays } from './overlays.js';
import { Playback } from './playback.js';
import { readPageData } from './view_data.js';

const data = readPageData(document);
const $ = (id) => document.getElementById(id);

const renderer = new WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
renderer.setSize(window.innerWidth, window.innerHeight);
$('view').appendChild(renderer.domElement);

const scene = new Scene();
scene.background = new Color('#1b1e24');
scene.add(new HemisphereLight('#ffffff', '#404040', 1.6), new AmbientLight('#ffffff', 0.4));
const sun = new DirectionalLight('#ffffff', 2.2);
sun.position.set(3, -4, 6);
scene.add(sun);

const machine = new Machine(data, scene);
const size = machine.size;
const grid = new GridHelper(8 * size, 16, '#555a66', '#33373f');
grid.rotation.x = Math.PI / 2;  // B's x-y plane: z is up
grid.position.z = -0.041 * size;
scene.add(grid);
const overlays = new Overlays(data, machine, scene);
overlays.visible = data.mode === 'check';

const camera = new PerspectiveCamera(40, window.innerWidth / window.innerHeight, 0.01 * size, 100 * size);
camera.up.set(0, 0, 1);
const height = data.bodyPosition(0, 0)[2];
camera.position.set(2.6 * size, -3.4 * size, height + 1.6 * size);
const controls = new OrbitControls(camera, renderer.domElement);
controls.target.set(0, 0, 0.6 * height);
controls.enableDamping = true;
controls.update();

const scales = legScales(data);
let scaleName = 'force';
const playback = new Playback(data.time(0), data.time(data.frameCount - 1));
let shownFrame = -1;

function describe(value, scale) {
  return value ? `${scale.format(value.value)} (leg ${value.leg}, t = ${value.t.toFixed(2)} s)` : 'n/a';
}

function showFrame(frame) {
  const scale = scales[scaleName];
  const values = scale.values(frame);
  machine.show(frame, (leg) => scale.colour(values[leg]));
  if (overlays.visible) overlays.show();  // hidden ones are placed when shown
  shownFrame = frame;
  const t = data.time(frame);
  $('time').textContent = `t = ${t.toFixed(2)} s of ${playback.t1.toFixed(2)} s`;
  $('slider').value = String(frame);
  const lengths = data.legLengths(frame);
  const forces = data.legForces(frame);
  const margins = data.strokeMargins ? data.strokeMargins(frame) : null;
  legCells.forEach(([L, F, margin], i) => {
    L.textContent = lengths[i].toFixed(4);
    F.textContent = Number.isFinite(forces[i]) ? forces[i].toFixed(1) : '–';
    margin.textContent = margins ? (1000 * margins[i]).toFixed(1) : '–';
  });
  plot.showCursor(t);
}

function setScale(name) {
  scaleName = name;
  $('colour-by').value = name;
  drawLegend($('legend'), scales[name]);
  showFrame(shownFrame < 0 ? 0 : shownFrame);
}

function updatePlayButton() {
  $('play').textContent = playback.playing ? 'Pause' : 'Play';
  $('speed').textContent = `${playback.speed}×`;
}

// The legs table: rows made once, their texts changed per frame.
const legCells = LEG_COLOURS.map((colour, i) => {
  const row = $('legs').insertRow();
  const number = row.insertCell();
  number.textContent = String(i + 1);
  number.style.color = colour;
  return [row.insertCell(), row.insertCell(), row.insertCell()];
});

const plot = new ForcePlot($('plot'), $('plot-cursor'), data, (t) => {
  playback.seek(t);
  showFrame(data.frameAt(t));
});

// --- controls: mouse on the buttons, keys for everything
$('title').textContent = `${data.title} — ${data.params}`;
const over = data.frameCount === 1 ? 'at this pose' : 'of the run';
$('worst').innerHTML =
  `largest |F| ${over}: ${describe(data.worst.force, scales.force)}` +
  (scales.margin ? `<br>smallest stroke margin ${over}: ${describe(data.worst.stroke_margin, scales.margin)}` : '');
$('slider').max = String(data.frameCount - 1);
$('slider').addEventListener('input', () => {
  const frame = Number($('slider').value);
  playback.seek(data.time(frame));
  showFrame(frame);
});
// A clicked button gives the focus back, so that Space does not press it again besides playing.
function onClick(id, action) {
  $(id).addEventListener('click', (event) => {
    action();
    updatePlayButton();
    event.currentTarget.blur();
  });
}
onClick('play', () => playback.toggle());
onClick('slower', () => playback.changeSpeed(-1));
onClick('faster', () => playback.changeSpeed(1));
$('colour-by').addEventListener('change', () => { setScale($('colour-by').value); $('colour-by').blur(); });
$('frames').checked = overlays.visible;
function showOverlays(on) {
  overlays.visible = on;
  $('frames').checked = on;
  if (on) overlays.show();
}
$('frames').addEventListener('change', () => { showOverlays($('frames').checked); $('frames').blur(); });
if (!scales.margin) $('colour-by').querySelector('option[value=margin]').disabled = true;
// One pose: nothing to play, no force history to plot.
if (data.frameCount === 1) {
  for (const id of ['playback', 'time', 'plot', 'plot-cursor']) $(id).hidden = true;
}

function step(frames) {
  const frame = Math.min(data.frameCount - 1, Math.max(0, shownFrame + frames));
  playback.seek(data.time(frame));
  showFrame(frame);
}
// Keys that the focused slider handles itself are left to it.
const SLIDER_KEYS = new Set(['ArrowRight', 'ArrowLeft', 'ArrowUp', 'ArrowDown', 'PageUp', 'PageDown', 'Home', 'End']);
window.addEventListener('keydown', (event) => {
  if (event.target instanceof HTMLSelectElement) return;
  if (event.target === $('slider') && SLIDER_KEYS.has(event.key)) return;
  const actions = {
    ' ': () => { playback.toggle(); updatePlayButton(); },
    ArrowRight: () => step(1),
    ArrowLeft: () => step(-1),
    PageUp: () => step(100),
    PageDown: () => step(-100),
    Home: () => step(-data.frameCount),
    End: () => step(data.frameCount),
    '+': () => { playback.changeSpeed(1); updatePlayButton(); },
    '-': () => { playback.changeSpeed(-1); updatePlayButton(); },
    c: () => { if (scales.margin) setScale(scaleName === 'force' ? 'margin' : 'force'); },
    f: () => showOverlays(!overlays.visible),
  };
  const action = actions[event.key];
  if (action) {
    action();
    event.preventDefault();
  }
});
window.addEventListener('resize', () => {
  camera.aspect = window.innerWidth / window.innerHeight;
  camera.updateProjectionMatrix();
  renderer.setSize(window.innerWidth, window.innerHeight);
});

// --- the loop; the screen-frame intervals and the page's own work per frame are kept for the 60 fps
// check (the browser test prints them)
const frameIntervals = [];
const frameWork = [];
let lastStamp = null;
function keep(list, value) {
  list.push(value);
  if (list.length > 1000) list.shift();
}
function animate(now) {
  const start = performance.now();
  if (lastStamp !== null) keep(frameIntervals, now - lastStamp);
  lastStamp = now;
  playback.tick(now);
  if (playback.playing) {
    const frame = data.frameAt(playback.time);
    if (frame !== shownFrame) showFrame(frame);
  }
  controls.update();
  renderer.render(scene, camera);
  keep(frameWork, performance.now() - start);
  requestAnimationFrame(animate);
}

setScale('force');
updatePlayButton();
renderer.render(scene, camera);
requestAnimationFrame(animate);

window.flightsimView = {
  ready: true,
  mode: data.mode,
  frameCount: data.frameCount,
  sampleIndex: data.sampleIndex,
  time: data.time,
  currentFrame: () => shownFrame,
  drawnLegLengths: () => machine.drawnLegLengths(),
  drawnLegEnds: () => machine.legs.map((leg) => [leg.from.toArray(), leg.to.toArray()]),
  platformPosition: () => machine.platformPosition(),
  play: () => { if (!playback.playing) playback.toggle(); updatePlayButton(); },
  pause: () => { if (playback.playing) playback.toggle(); updatePlayButton(); },
  // The last `count` screen-frame intervals and the page's work in each of those frames, ms.
  frameTiming: (count) => ({ intervals: frameIntervals.slice(-count), work: frameWork.slice(-count),
    drawCalls: renderer.info.render.calls, triangles: renderer.info.render.triangles }),
  camera: () => new Vector3().copy(camera.position).toArray(),
};
