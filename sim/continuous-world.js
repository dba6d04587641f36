'use strict';
// A continuous arena with one robot: pose, motion with collision, sensors, visit counts.
// Poses are fixed-point (x, y in 1/1024 cm, heading in 1/1000 degree, all integers), so a move
// and its reverse return exactly to the same pose on every engine, and the cycle detector can
// compare poses for equality. Motion is resolved analytically (a swept circle against the static
// segments) rather than by stepping the physics engine; see docs/sim.md.
const { createMatterArena, segmentsOf, placeRobot } = require('./matter-bodies');
const { createSegmentGrid } = require('./segment-grid');
const { createFloorMap } = require('./floor-map');
const { readingOf, createColourClassifier } = require('./colour-sensor');
const { insideShape } = require('./shapes');
const { createRng } = require('./rng');
const { MOVED, BUMPED } = require('./motion-codes');

const FIXED = 1024; // fixed-point units per cm (a power of two: conversions to cm are exact)
const MILLI = 1000; // heading units per degree
const FULL_TURN = 360 * MILLI;
const SKIN_CM = 1 / 64; // a blocked robot stops this far short of the wall
const BUMP_RANGE_CM = 2 * SKIN_CM; // the bumper is pressed when the wall is this close ahead

// Unit vectors for whole degrees, exact on the axes so axis-aligned motion stays exact.
const COS = new Float64Array(360);
const SIN = new Float64Array(360);
for (let d = 0; d < 360; d += 1) {
  COS[d] = d % 90 === 0 ? [1, 0, -1, 0][d / 90] : Math.cos((d * Math.PI) / 180);
  SIN[d] = d % 90 === 0 ? [0, 1, 0, -1][d / 90] : Math.sin((d * Math.PI) / 180);
}

/** Rounds half away from zero, so +v and −v round to exact opposites (reversible moves). */
function roundSymmetric(v) {
  return v < 0 ? -Math.round(-v) : Math.round(v);
}

function normaliseHeading(milli) {
  const h = milli % FULL_TURN;
  return h < 0 ? h + FULL_TURN : h;
}

function createContinuousWorld(arena, profile, { seed = 0 } = {}) {
  const matter = createMatterArena(arena, profile, arena.start[0]);
  const bounds = { minX: 0, minY: 0, maxX: arena.width, maxY: arena.height };
  // One step (plus the noise's stretch) is the sweep the runner makes nearly every step.
  const stepReach = profile.bodyRadiusCm + profile.stepLengthCm * (1 + profile.noise.moveFraction);
  const segments = createSegmentGrid(segmentsOf(matter.statics), bounds, stepReach);
  const floor = createFloorMap(arena);
  const classifier = createColourClassifier(profile);
  const readings = floor.palette.map((colour) => readingOf(colour, profile));
  const paletteNames = readings.map((rgb) => classifier.classify(rgb));
  const matchCache = new Map(); // target -> Uint8Array over palette indices (noise-free readings)
  let lastTarget = null;
  let lastRow = null;
  const radius = profile.bodyRadiusCm;
  const noise = profile.noise;
  const moveNoise = noise.moveFraction;
  const cellSize = arena.cellSize;
  const stepCm = profile.stepLengthCm;
  const noisy = noise.distanceCm > 0 || noise.colourRgb > 0 || noise.moveFraction > 0 || noise.turnDeg > 0;
  const visitCols = Math.ceil(arena.width / arena.cellSize);
  const visitRows = Math.ceil(arena.height / arena.cellSize);
  const visits = { width: visitCols, height: visitRows, counts: new Uint32Array(visitCols * visitRows) };

  let rng;
  let xi;
  let yi;
  let hm;
  let dirX;
  let dirY;
  let distanceCache; // the ultrasonic reading for the current pose (noise-free), or -1
  let lastTravel = 0; // cm the last drive() covered (negative: backwards)
  let stepMx; // fixed-point displacement of one free step forward at the current heading
  let stepMy;

  function setHeading(milli) {
    hm = normaliseHeading(milli);
    if (hm % MILLI === 0) {
      dirX = COS[hm / MILLI];
      dirY = -SIN[hm / MILLI]; // y grows downwards; heading 90 points up the screen
    } else {
      const rad = (hm / MILLI) * (Math.PI / 180);
      dirX = Math.cos(rad);
      dirY = -Math.sin(rad);
    }
    stepMx = roundSymmetric(stepCm * dirX * FIXED);
    stepMy = roundSymmetric(stepCm * dirY * FIXED);
    distanceCache = -1;
  }

  function setPose({ x, y, heading }) {
    xi = Math.round(x * FIXED);
    yi = Math.round(y * FIXED);
    setHeading(Math.round(heading * MILLI));
  }

  function reset({ seed: newSeed = seed } = {}) {
    rng = createRng(newSeed);
    visits.counts.fill(0);
    setPose(arena.start[Math.abs(Math.trunc(newSeed)) % arena.start.length]);
  }

  /** Uniform noise in [−amount, amount) from the world's seeded generator. */
  function jitter(amount) {
    return amount > 0 ? (2 * rng.next() - 1) * amount : 0;
  }

  /**
   * Drives the body cm along the heading (negative: backwards); stops at the first wall.
   * Returns MOVED | BUMPED bits (no allocation: the runner calls this every step).
   */
  function drive(cm) {
    // The common case, a plain step with nothing near: the precomputed displacement. It is the
    // very number the general path below would compute (same operations, same order).
    if ((cm === stepCm || cm === -stepCm) && moveNoise === 0 && segments.nothingNear(xi / FIXED, yi / FIXED)) {
      xi += cm < 0 ? -stepMx : stepMx;
      yi += cm < 0 ? -stepMy : stepMy;
      lastTravel = cm;
      distanceCache = -1;
      return MOVED;
    }
    const wanted = moveNoise > 0 ? cm * (1 + jitter(moveNoise)) : cm;
    const sign = wanted < 0 ? -1 : 1;
    const dx = dirX * sign;
    const dy = dirY * sign;
    const px = xi / FIXED;
    const py = yi / FIXED;
    const distance = Math.abs(wanted);
    const free = segments.sweepCircle(px, py, dx, dy, radius, distance);
    const bumped = free < distance;
    const travel = bumped ? Math.max(0, free - SKIN_CM) : distance;
    const mx = roundSymmetric(travel * dx * FIXED);
    const my = roundSymmetric(travel * dy * FIXED);
    xi += mx;
    yi += my;
    lastTravel = travel * sign;
    if (mx === 0 && my === 0) return bumped ? BUMPED : 0;
    distanceCache = -1;
    return MOVED | (bumped ? BUMPED : 0);
  }

  function advance(cm) {
    const code = drive(cm);
    return { moved: lastTravel, bumped: (code & BUMPED) !== 0 };
  }

  /** `forward-until-bump`: one sweep up to maxCm (never further, as the profile bounds it). */
  function driveUntilBump(maxCm) {
    return drive(maxCm);
  }

  function rotate(deg) {
    setHeading(hm + Math.round((deg + jitter(noise.turnDeg)) * MILLI));
  }

  /** The ultrasonic reading; `exact` leaves the noise out (and draws nothing from the generator). */
  function distanceCm(exact = false) {
    if (distanceCache < 0) {
      const ox = xi / FIXED + dirX * profile.sensorOffsetCm;
      const oy = yi / FIXED + dirY * profile.sensorOffsetCm;
      const hit = segments.castRay(ox, oy, dirX, dirY, profile.ultrasonicMaxCm);
      distanceCache = hit === Infinity ? profile.ultrasonicMaxCm : Math.min(profile.ultrasonicMaxCm, Math.round(hit));
    }
    if (exact || noise.distanceCm <= 0) return distanceCache;
    return Math.max(0, Math.min(profile.ultrasonicMaxCm, Math.round(distanceCache + jitter(noise.distanceCm))));
  }

  function bumped() {
    return segments.sweepCircle(xi / FIXED, yi / FIXED, dirX, dirY, radius, BUMP_RANGE_CM) < BUMP_RANGE_CM;
  }

  /** Palette index under the sensor spot, or `lookAhead` cm further along the heading. */
  function paletteIndexAt(lookAhead) {
    const reach = profile.sensorOffsetCm + lookAhead;
    return floor.colourAt(xi / FIXED + dirX * reach, yi / FIXED + dirY * reach);
  }

  function noisyReading(index, exact = false) {
    const rgb = readings[index];
    if (exact || noise.colourRgb <= 0) return rgb;
    return rgb.map((c) => Math.max(0, Math.min(255, Math.round(c + jitter(noise.colourRgb)))));
  }

  function colourReading(lookAhead, exact) {
    const rgb = noisyReading(paletteIndexAt(lookAhead), exact);
    return { r: rgb[0], g: rgb[1], b: rgb[2], name: classifier.classify(rgb) };
  }

  /** `colour-ahead? target`: the spot one step ahead of the sensor (NetLogo's patch-ahead). */
  function colourAheadMatches(target) {
    const index = paletteIndexAt(profile.stepLengthCm);
    if (noise.colourRgb > 0) return classifier.matches(noisyReading(index), target);
    // Programs ask about one or two colours over and over: remember the last one asked.
    if (target !== lastTarget) {
      lastRow = matchCache.get(target);
      if (!lastRow) {
        lastRow = Uint8Array.from(readings, (rgb) => (classifier.matches(rgb, target) ? 1 : 0));
        matchCache.set(target, lastRow);
      }
      lastTarget = target;
    }
    return lastRow[index] === 1;
  }

  function colourName() {
    const index = paletteIndexAt(0);
    return noise.colourRgb > 0 ? classifier.classify(noisyReading(index)) : paletteNames[index];
  }

  function goalReached() {
    return arena.goal !== null && insideShape(arena.goal, xi / FIXED, yi / FIXED);
  }

  /** Adds one visit to the cell under the body centre and returns that cell's index. */
  function markVisit() {
    const c = Math.min(visitCols - 1, Math.max(0, Math.floor(xi / FIXED / cellSize)));
    const r = Math.min(visitRows - 1, Math.max(0, Math.floor(yi / FIXED / cellSize)));
    const cell = r * visitCols + c;
    visits.counts[cell] += 1;
    return cell;
  }

  reset({ seed });

  return {
    arena,
    profile,
    kind: 'continuous',
    noisy,
    visits,
    matter,
    get pose() { return { x: xi / FIXED, y: yi / FIXED, heading: hm / MILLI }; },
    set pose(pose) { setPose(pose); },
    /** The pose as exact integers (fixed-point), for equality tests. */
    poseKey: () => [xi, yi, hm],
    /** The same, written into out[0..2] (no allocation, for the cycle detector). */
    readPoseKey(out) { out[0] = xi; out[1] = yi; out[2] = hm; },
    advance,
    drive,
    driveUntilBump,
    rotate,
    reset,
    distanceCm,
    bumped,
    colourAheadMatches,
    colourName,
    goalReached,
    foodAhead: () => false,
    foodEaten: () => 0,
    foodLeft: () => 0,
    markVisit,
    randomDraws: () => rng.draws(),
    /**
     * A snapshot of every sensor, as the NXT twin and the app's monitors show them. `exact`:
     * the noise-free truth, drawing nothing from the generator (trace frames use it, so tracing
     * an episode never changes it).
     */
    sense({ exact = false } = {}) {
      return {
        distanceCm: distanceCm(exact),
        colour: colourReading(0, exact),
        colourAhead: colourReading(profile.stepLengthCm, exact),
        bump: bumped(),
        goalReached: goalReached(),
        foodAhead: false,
      };
    },
    /** Moves the matter-js robot body to the current pose (for engine-based views and tests). */
    syncBody() { placeRobot(matter.robot, xi / FIXED, yi / FIXED, hm / MILLI); return matter.robot; },
  };
}

module.exports = { createContinuousWorld, FIXED };
