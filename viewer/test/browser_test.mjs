// Browser test of the 3-D page (ctest "viewer.browser", label browser) in Debian's headless Chromium
// through puppeteer-core: the default paper run's view.html is at most 5 MB, loads offline with no
// console error, draws a WebGL canvas that is not blank, draws legs as long as trajectory.csv's L,
// moves the machine when the slider moves; `flightsim view`'s check page draws the lengths `flightsim
// ik` prints. Saves a screenshot and prints the screen-frame timing of a replay.
// Exit 0 passed, 1 failed, 77 skipped (no chromium, unless FLIGHTSIM_REQUIRE_BROWSER=1).
// Usage: node browser_test.mjs --flightsim BIN --node-modules DIR --work DIR [--screenshot FILE]
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, rmSync, statSync } from 'node:fs';
import { createRequire } from 'node:module';
import { delimiter, join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { parseArgs } from 'node:util';

const { values: args } = parseArgs({ options: { flightsim: { type: 'string' }, 'node-modules': { type: 'string' }, work: { type: 'string' },
  screenshot: { type: 'string' } } });
const MAX_PAGE_BYTES = 5e6;  // the issue's bound for the default paper run at 100 Hz
// Positions reach the page as float32: each coordinate within 2^-24 of its size (round to nearest).
const FLOAT32_HALF_ULP = 2 ** -24;
// The CSV's L comes from the generated solver, the hinge points from the reference: they agree to
// rounding of a few dozen operations on metre-sized numbers.
const SOLVER_AGREEMENT = 1e-12;  // m

let failures = 0;
let passes = 0;
function check(condition, what) {
  if (condition) {
    passes += 1;
    console.log(`ok: ${what}`);
  } else {
    failures += 1;
    console.log(`FAILED: ${what}`);
  }
}

function findChromium() {
  if (process.env.CHROMIUM) return process.env.CHROMIUM;
  for (const dir of (process.env.PATH ?? '').split(delimiter)) {
    for (const name of ['chromium', 'chromium-browser']) if (existsSync(join(dir, name))) return join(dir, name);
  }
  return null;
}

const chromium = findChromium();
if (!chromium) {
  const message = 'chromium not found (apt-get install chromium, or bash .ci/install-deps)';
  if (process.env.FLIGHTSIM_REQUIRE_BROWSER === '1') {
    console.log(`FAILED: ${message}; FLIGHTSIM_REQUIRE_BROWSER=1 requires the browser test to run`);
    process.exit(1);
  }
  console.log(`SKIPPED: ${message}`);
  process.exit(77);
}
const puppeteer = createRequire(join(resolve(args['node-modules']), 'noop.js'))('puppeteer-core');

const work = resolve(args.work);
rmSync(work, { recursive: true, force: true });
mkdirSync(work, { recursive: true });
const flightsim = (...command) => execFileSync(args.flightsim, command, { cwd: work, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });

function readCsv(path) {
  const [header, ...rows] = readFileSync(path, 'utf8').trim().split('\n');
  const columns = header.split(',');
  const L = columns.map((c, i) => [c, i]).filter(([c]) => /^L[1-6]$/.test(c)).map(([, i]) => i);
  return rows.map((row) => {
    const fields = row.split(',').map(Number);
    return L.map((i) => fields[i]);
  });
}

// The six drawn leg lengths against expected ones, each within the float32 rounding of its upper end.
function legsMatch(ends, expected) {
  const drawn = ends.map(([from, to]) => Math.hypot(to[0] - from[0], to[1] - from[1], to[2] - from[2]));
  const worst = Math.max(...drawn.map((length, i) => {
    const tolerance = FLOAT32_HALF_ULP * Math.hypot(...ends[i][1]) + SOLVER_AGREEMENT;
    return Math.abs(length - expected[i]) / tolerance;
  }));
  return { drawn, worst };  // worst <= 1: every leg within its tolerance
}

async function canvasStatistics(page) {
  return page.evaluate(() => {
    const source = document.querySelector('#view canvas');
    const canvas = document.createElement('canvas');
    canvas.width = source.width;
    canvas.height = source.height;
    const context = canvas.getContext('2d');
    context.drawImage(source, 0, 0);
    const pixels = context.getImageData(0, 0, canvas.width, canvas.height).data;
    const [r0, g0, b0] = [pixels[0], pixels[1], pixels[2]];  // a corner: background
    let sum = 0;
    let sumSquares = 0;
    let differing = 0;
    const colours = new Set();
    for (let i = 0; i < pixels.length; i += 4) {
      const luminance = 0.2126 * pixels[i] + 0.7152 * pixels[i + 1] + 0.0722 * pixels[i + 2];
      sum += luminance;
      sumSquares += luminance * luminance;
      if (Math.abs(pixels[i] - r0) + Math.abs(pixels[i + 1] - g0) + Math.abs(pixels[i + 2] - b0) > 24) differing += 1;
      colours.add((pixels[i] >> 4) * 256 + (pixels[i + 1] >> 4) * 16 + (pixels[i + 2] >> 4));
    }
    const n = pixels.length / 4;
    const mean = sum / n;
    return { mean, deviation: Math.sqrt(sumSquares / n - mean * mean), foreground: differing / n, colours: colours.size,
      pixels: Array.from(pixels.filter((_, i) => i % 4 === 0 && (i / 4) % 7 === 0)) };
  });
}

function changedFraction(a, b) {
  let changed = 0;
  for (let i = 0; i < a.length; ++i) if (Math.abs(a[i] - b[i]) > 24) changed += 1;
  return changed / a.length;
}

async function openPage(browser, file) {
  const page = await browser.newPage();
  await page.setViewport({ width: 1280, height: 800 });
  const problems = [];
  page.on('console', (message) => { if (message.type() === 'error') problems.push(`console error: ${message.text()}`); });
  page.on('pageerror', (error) => problems.push(`page error: ${error.message}`));
  await page.setRequestInterception(true);
  page.on('request', (request) => {
    const url = request.url();
    if (url.startsWith('file:') || url.startsWith('data:') || url.startsWith('blob:')) request.continue();
    else { problems.push(`network request: ${url}`); request.abort(); }
  });
  const start = Date.now();
  await page.goto(pathToFileURL(file).href, { waitUntil: 'load' });
  await page.waitForFunction(() => window.flightsimView?.ready === true, { timeout: 30000 });
  console.log(`loaded ${file} in ${Date.now() - start} ms`);
  await new Promise((done) => setTimeout(done, 500));  // a few rendered frames
  return { page, problems };
}

async function setSlider(page, frame) {
  await page.evaluate((value) => {
    const slider = document.getElementById('slider');
    slider.value = String(value);
    slider.dispatchEvent(new Event('input', { bubbles: true }));
  }, frame);
  await page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))));
}

const browser = await puppeteer.launch({
  executablePath: chromium,
  headless: true,
  // --no-sandbox: CI runs as root, where Chromium's sandbox cannot start. WebGL through SwiftShader
  // (software), as on a machine without a GPU.
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--window-size=1280,800'],
});
try {
  // --- the replay page of the default paper run
  flightsim('simulate', '--scenario', 'paper', '--out', 'run');
  const runPage = join(work, 'run', 'view.html');
  const bytes = statSync(runPage).size;
  check(bytes <= MAX_PAGE_BYTES, `paper run at 100 Hz: view.html is ${(bytes / 1e6).toFixed(2)} MB (<= 5 MB)`);
  const csv = readCsv(join(work, 'run', 'trajectory.csv'));
  const { page, problems } = await openPage(browser, runPage);
  const view = await page.evaluate(() => ({ frames: window.flightsimView.frameCount, mode: window.flightsimView.mode }));
  check(view.mode === 'replay' && view.frames === csv.length, `replay page with ${view.frames} frames, CSV ${csv.length} rows`);

  const first = await canvasStatistics(page);
  check(first.deviation > 10 && first.foreground > 0.05 && first.colours > 50,
    `WebGL canvas not blank: luminance ${first.mean.toFixed(1)} ± ${first.deviation.toFixed(1)}, ` +
    `${(100 * first.foreground).toFixed(1)} % foreground, ${first.colours} colours`);

  for (const frame of [0, Math.round(view.frames / 3), view.frames - 1]) {
    await setSlider(page, frame);
    const state = await page.evaluate(() => ({
      frame: window.flightsimView.currentFrame(), ends: window.flightsimView.drawnLegEnds(),
      sample: window.flightsimView.sampleIndex(window.flightsimView.currentFrame()) }));
    const { drawn, worst } = legsMatch(state.ends, csv[state.sample]);
    check(state.frame === frame && worst <= 1,
      `slider at frame ${frame} (CSV row ${state.sample}): drawn legs ${drawn.map((l) => l.toFixed(6)).join(', ')} m ` +
      `equal L of trajectory.csv (worst ${worst.toFixed(2)} of the float32 tolerance)`);
  }

  await setSlider(page, 0);
  const before = await page.evaluate(() => window.flightsimView.platformPosition());
  const pixelsBefore = (await canvasStatistics(page)).pixels;
  await setSlider(page, Math.round(view.frames / 3));
  const after = await page.evaluate(() => window.flightsimView.platformPosition());
  const pixelsAfter = (await canvasStatistics(page)).pixels;
  const moved = Math.hypot(after[0] - before[0], after[1] - before[1], after[2] - before[2]);
  const changed = changedFraction(pixelsBefore, pixelsAfter);
  check(moved > 1e-3 && changed > 0.002,
    `moving the slider moves the machine: platform by ${(1000 * moved).toFixed(1)} mm, ${(100 * changed).toFixed(2)} % of pixels changed`);
  if (args.screenshot) {
    await page.screenshot({ path: args.screenshot });
    check(statSync(args.screenshot).size > 10000, `screenshot saved: ${args.screenshot}`);
  }

  // The keyboard: a step, the overlays, the colour scale, play.
  const frameNow = await page.evaluate(() => window.flightsimView.currentFrame());
  await page.keyboard.press('ArrowRight');
  const stepped = await page.evaluate(() => window.flightsimView.currentFrame());
  check(stepped === frameNow + 1, `→ steps one frame (${frameNow} to ${stepped})`);
  const plain = (await canvasStatistics(page)).pixels;
  await page.keyboard.press('f');
  await page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))));
  const withOverlays = (await canvasStatistics(page)).pixels;
  const overlaysOn = await page.evaluate(() => document.getElementById('frames').checked);
  check(overlaysOn && changedFraction(plain, withOverlays) > 0.002, `F shows frames, hinge numbers and limits (${(100 * changedFraction(plain, withOverlays)).toFixed(2)} % of pixels changed)`);
  await page.keyboard.press('c');
  const legend = await page.evaluate(() => document.getElementById('legend').textContent);
  check(legend.includes('stroke margin') && legend.includes('mm'), `C colours the legs by stroke margin: "${legend}"`);
  await page.keyboard.press(' ');
  await new Promise((done) => setTimeout(done, 1500));
  const played = await page.evaluate(() => window.flightsimView.currentFrame());
  check(played > stepped, `Space plays: frame ${stepped} to ${played} in 1.5 s (real time: about 150 at 100 Hz)`);
  await page.keyboard.press(' ');
  await page.keyboard.press('f');  // back to the default view for the timing
  await page.keyboard.press('c');

  // Screen-frame timing while replaying (not a pass/fail check: it measures this machine).
  await page.evaluate(() => window.flightsimView.play());
  await new Promise((done) => setTimeout(done, 3000));
  const timing = await page.evaluate(() => window.flightsimView.frameTiming(150));
  await page.evaluate(() => window.flightsimView.pause());
  const summary = (values) => {
    const sorted = [...values].sort((a, b) => a - b);
    const mean = sorted.reduce((a, b) => a + b, 0) / sorted.length;
    return `mean ${mean.toFixed(1)} ms, median ${sorted[sorted.length >> 1].toFixed(1)} ms, ` +
      `95th percentile ${sorted[Math.floor(0.95 * sorted.length)].toFixed(1)} ms`;
  };
  console.log(`timing while playing (${timing.intervals.length} screen frames): frame interval ${summary(timing.intervals)}; ` +
    `page work per frame (scene update and WebGL calls, main thread) ${summary(timing.work)}; ` +
    `${timing.drawCalls} draw calls, ${timing.triangles} triangles per frame`);
  check(problems.length === 0, `replay page: no console error, page error or network request${problems.length ? `: ${problems.join('; ')}` : ''}`);
  await page.close();

  // --- the check page of one pose
  const pose = '0,0,0.05,0,0,0.1745';
  flightsim('view', '--pose', pose, '--out', 'pose.html');
  const ik = JSON.parse(flightsim('ik', '--pose', pose)).L;
  const check_ = await openPage(browser, join(work, 'pose.html'));
  const state = await check_.page.evaluate(() => ({ mode: window.flightsimView.mode, ends: window.flightsimView.drawnLegEnds(),
    overlays: document.getElementById('frames').checked }));
  const { worst } = legsMatch(state.ends, ik);
  check(state.mode === 'check' && state.overlays, 'check page shows frames, hinge numbers and limits');
  check(worst <= 1, `check page: drawn legs equal flightsim ik's L (worst ${worst.toFixed(2)} of the float32 tolerance)`);
  const stats = await canvasStatistics(check_.page);
  check(stats.deviation > 10 && stats.foreground > 0.05, `check page canvas not blank (${(100 * stats.foreground).toFixed(1)} % foreground)`);
  check(check_.problems.length === 0, `check page: no console error${check_.problems.length ? `: ${check_.problems.join('; ')}` : ''}`);
  if (args.screenshot) await check_.page.screenshot({ path: args.screenshot.replace(/\.png$/, '-check.png') });
} finally {
  await browser.close();
}
console.log(`${passes} passed, ${failures} failed`);
process.exit(failures === 0 ? 0 : 1);
