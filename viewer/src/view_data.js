// The page's data (the "flightsim-view 1" JSON that runtime/output/view_page.h writes), unpacked:
// per-frame arrays become Float32Arrays, and accessors hide the frame-major layout.

function float32Array(base64) {
  const bytes = Uint8Array.from(atob(base64), (c) => c.charCodeAt(0));
  // The C++ side writes little-endian; every browser this runs on is little-endian too.
  return new Float32Array(bytes.buffer);
}

function vectors(list) {
  return list.map(([x, y, z]) => ({ x, y, z }));
}

export function readViewData(json) {
  if (json.format !== 'flightsim-view 1') throw new Error(`unknown page data format ${json.format}`);
  const frames = json.frames;
  const count = frames.count;
  const bodyCount = json.bodies.length;
  const arrays = {
    t: float32Array(frames.t),
    position: float32Array(frames.body_position),
    quaternion: float32Array(frames.body_quaternion),
    hinges: float32Array(frames.platform_hinges),
    L: float32Array(frames.L),
    F: float32Array(frames.F),
    margin: frames.stroke_margin ? float32Array(frames.stroke_margin) : null,
  };
  const expected = { t: 1, position: 3 * bodyCount, quaternion: 4 * bodyCount, hinges: 18, L: 6, F: 6, margin: 6 };
  for (const [name, perFrame] of Object.entries(expected)) {
    if (arrays[name] && arrays[name].length !== perFrame * count)
      throw new Error(`page data: ${name} has ${arrays[name].length} numbers, expected ${perFrame * count}`);
  }
  const six = (array, frame) => Array.from(array.subarray(6 * frame, 6 * frame + 6));
  return {
    mode: json.mode,
    title: json.title,
    params: json.params,
    baseHinges: vectors(json.base_hinges),
    platformHingesLocal: vectors(json.platform_hinges),
    bodies: json.bodies,
    limits: json.limits,
    worst: json.worst,
    frameCount: count,
    sampleIndex: (frame) => Math.min(frame * json.stride, json.sample_count - 1),
    time: (frame) => arrays.t[frame],
    bodyPosition: (frame, body) => arrays.position.subarray(3 * (frame * bodyCount + body), 3 * (frame * bodyCount + body) + 3),
    bodyQuaternion: (frame, body) =>
      arrays.quaternion.subarray(4 * (frame * bodyCount + body), 4 * (frame * bodyCount + body) + 4),
    platformHinge: (frame, leg) => arrays.hinges.subarray(18 * frame + 3 * leg, 18 * frame + 3 * leg + 3),
    legLengths: (frame) => six(arrays.L, frame),
    legForces: (frame) => six(arrays.F, frame),
    strokeMargins: arrays.margin ? (frame) => six(arrays.margin, frame) : null,
    allForces: arrays.F,
    allMargins: arrays.margin,
    // Index of the last frame at or before time t (frames are sorted by time).
    frameAt(t) {
      let lo = 0;
      let hi = count - 1;
      while (lo < hi) {
        const mid = (lo + hi + 1) >> 1;
        if (arrays.t[mid] <= t) lo = mid;
        else hi = mid - 1;
      }
      return lo;
    },
  };
}

export function readPageData(documentRef) {
  return readViewData(JSON.parse(documentRef.getElementById('flightsim-data').textContent));
}
