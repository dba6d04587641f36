'use strict';
// A continuous arena with one robot: pose, motion with collision, sensors, visit counts.
// Poses are fixed-point (x, y in 1/1024 cm, intended heading in 1/1000 degree, all integers), so a
// move and its reverse return exactly to the same pose on every engine, and the cycle detector can
// compare poses for equality. The robot moves as its wheels can, by whole wheel degrees
// (drive-train.js): a step covers round(step·degPerCm) wheel degrees and the body faces the
// physical heading those whole spin degrees give, a pure function of the intended heading (which
// is what the pose key holds). Motion is resolved analytically (a swept circle against the static
// segments) rather than by stepping the physics engine; see docs/sim.md.
const { createMatterArena, segmentsOf, placeRobot } = require('./matter-bodies');
const { createSegmentGrid } = require('./segment-grid');
const { createFloorMap } = require('./floor-map');
const { readingOf, createColourClassifier } = require('./colour-sensor');
const { approximateRgb } = require('../lang/approximate-rgb');
const { insideShape } = require('./shapes');
const { createRng } = require('./rng');
const { MOVED, BUMPED, PRESSED } = require('./motion-codes');
const { createDriveTrain, roundSymmetric } = require('./drive-train');

const NO_OTHERS = new Float64Array(0);
const DX = 0; // motion's entries
const DY = 1;
const TRAVELLED = 2;
const MAX_CACHED_SPINS = 1 << 16; // a megabyte of vectors; the default robot turns in 1,395 spins
const FIXED = 1024; // fixed-point units per cm (a power of two: conversions to cm are exact)
// Multiplying by a power of two's inverse is the very division by it (both exact), at a fraction
// of the cost: the steps convert fixed point to cm many times each.
const CM_PER_UNIT = 1 / FIXED;
const MILLI = 1000; // heading units per degree
const NO_TARGET = Symbol('no colour asked yet');
const RECENT_TARGETS = 4;
const FULL_TURN = 360 * MILLI;
const SKIN_CM = 1 / 64; // a blocked robot stops this far short of the wall
const BUMP_RANGE_CM = 2 * SKIN_CM; // the bumper is pressed when the wall is this close ahead
// A forward sweep looks this much further, to tell whether the bumper ends up pressed (the
// extra SKIN_CM covers the end pose's rounding to fixed point).
const PRESS_LOOKAHEAD_CM = BUMP_RANGE_CM + SKIN_CM;

// Unit vectors for whole degrees, exact on the axes so axis-aligned motion stays exact.
const COS = new Float64Array(360);
const SIN = new Float64Array(360);
for (let d = 0; d < 360; d += 1) {
  COS[d] = d % 90 === 0 ? [1, 0, -1, 0][d / 90] : Math.cos((d * Math.PI) / 180);
  SIN[d] = d % 90 === 0 ? [0, 1, 0, -1][d / 90] : Math.sin((d * Math.PI) / 180);
}

function normaliseHeading(milli) {
  const h = milli % FULL_TURN;
  return h < 0 ? h + FULL_TURN : h;
}

function createContinuousWorld(arena, profile, { seed = 0 } = {}) {
  const matter = createMatterArena(arena, profile, arena.start[0]);
  const bounds = { minX: 0, minY: 0, maxX: arena.width, maxY: arena.height };
  // One step (plus the noise's stretch) is the sweep the runner makes nearly every step.
  const stepReach = profile.bodyRadiusCm + profile.stepLengthCm * (1 + profile.noise.moveFraction) + PRESS_LOOKAHEAD_CM;
  const segments = createSegmentGrid(segmentsOf(matter.statics), bounds, stepReach);
  const floor = createFloorMap(arena);
  const classifier = createColourClassifier(profile);
  const readings = floor.palette.map((colour) => readingOf(colour, profile));
  const paletteNames = readings.map((rgb) => classifier.classify(rgb));
  const matchCache = new Map(); // target -> Uint8Array over palette indices (noise-free readings)
  // Programs ask about a few colours over and over (listing 5.5 asks two in turn): the rows of
  // the last few targets asked are found by comparing the target itself, before the map.
  // NO_TARGET, not null: a run-time colour that names nothing (`:c` = 1e309) arrives as null and
  // must get its own row.
  const recentTargets = new Array(RECENT_TARGETS).fill(NO_TARGET);
  const recentRows = new Array(RECENT_TARGETS).fill(null);
  let recentNext = 0;
  const radius = profile.bodyRadiusCm;
  const noise = profile.noise;
  const moveNoise = noise.moveFraction;
  const cellSize = arena.cellSize;
  const driveTrain = createDriveTrain(profile);
  const stepCm = profile.stepLengthCm;
  const stepTravel = driveTrain.straightCm(stepCm); // what one step's whole wheel degrees cover
  const noisy = noise.distanceCm > 0 || noise.colourRgb > 0 || noise.moveFraction > 0 || noise.turnDeg > 0;
  const visitCols = Math.ceil(arena.width / arena.cellSize);
  const visitRows = Math.ceil(arena.height / arena.cellSize);
  const visits = { width: visitCols, height: visitRows, counts: new Uint32Array(visitCols * visitRows) };

  let rng;
  let xi;
  let yi;
  let hm; // intended heading (milli-degrees): what the program asked for, the state the pose key holds
  let startMilli; // the heading at the last setPose: spins are counted from it
  let spin; // spin degrees of each wheel since then (the physical heading), reduced to one turn when exact
  // The unit vector along the physical heading and the cm the last drive() covered (negative:
  // backwards), in a typed array: numbers kept in a closure's variables are boxed afresh at
  // every change, and these change nearly every step.
  const motion = new Float64Array(3);
  let distanceCache; // the ultrasonic reading for the current pose (noise-free), or -1
  // The floor's palette index under the sensor and one step ahead of it for the current pose, or
  // -1: a program asks about several colours per step, the pose the same for all of them.
  let underIndex = -1;
  let aheadIndex = -1;
  let stepMx; // fixed-point displacement of one free step forward at the current heading
  let stepMy;
  let stepReady = false; // stepMx/stepMy are for the current heading (computed when first needed)
  // Answers that depend on the position only, kept until it changes (turns leave it alone).
  let freeAtXi = NaN; // nothing within a step's reach of (freeAtXi, freeAtYi): freeHere
  let freeAtYi = NaN;
  let freeHere = false;
  let cellAtXi = NaN; // the visit cell under (cellAtXi, cellAtYi): cell (a default step of 5 cm
  // crosses into the next 5 cm cell nearly every time, so bounds per cell would not pay)
  let cellAtYi = NaN;
  let cell = 0;
  // A move that left the body where it was (pushing at a wall) gives the same answer when asked
  // again from the same place, facing the same way, for the same distance: remember it.
  let stuckXi = NaN;
  let stuckYi = NaN;
  let stuckDirX = NaN;
  let stuckDirY = NaN;
  let stuckWanted = NaN;
  let stuckCode = 0;
  let stuckTravel = 0;
  // Unit vectors per whole spin (reduced to one turn), for the start heading directionsStart. A
  // profile whose turn takes more whole spins than MAX_CACHED_SPINS (a wheel of 1e-300 mm is
  // valid) computes each vector afresh: the same floats, without a table the size of its turn.
  const cachesSpins = driveTrain.fullTurnWhole > 0 && driveTrain.fullTurnWhole <= MAX_CACHED_SPINS;
  const directions = cachesSpins ? new Float64Array(2 * driveTrain.fullTurnWhole) : null;
  const directionsKnown = directions !== null ? new Uint8Array(driveTrain.fullTurnWhole) : null;
  let directionsStart = NaN;
  // Other robots in the same arena (sim/arena-robots.js): circles [x, y, radius, ...] in cm that
  // the sensors see and the body cannot enter. None in a one-robot episode (the checks are skipped).
  let others = NO_OTHERS;
  let otherCount = 0;

  /** The pose changed: what the sensors saw from the last one no longer holds. */
  function poseMoved() {
    distanceCache = -1;
    underIndex = -1;
    aheadIndex = -1;
  }

  /** The physical heading in degrees: the start heading turned by the whole spin degrees. */
  function physicalHeading() {
    const deg = startMilli / MILLI + driveTrain.turnDegOfSpin(spin);
    return deg >= 360 ? deg - 360 : deg < 0 ? deg + 360 : deg;
  }

  /** The unit vector along the physical heading into motion[DX], motion[DY] (y grows downwards: heading 90 points up). */
  function computeDirection() {
    const rad = physicalHeading() * (Math.PI / 180);
    motion[DX] = Math.cos(rad);
    motion[DY] = -Math.sin(rad);
  }

  /** Points the body along the physical heading (exact unit vectors on whole degrees). */
  function faceSpin(newSpin) {
    spin = driveTrain.reduceSpin(newSpin);
    if (spin === 0 && startMilli % MILLI === 0) {
      motion[DX] = COS[startMilli / MILLI];
      motion[DY] = -SIN[startMilli / MILLI];
    } else if (directions !== null && Number.isInteger(spin)) {
      // Whole spins repeat (a program turns by the same angles over and over): remember their
      // vectors, computed once by the same expression, so cached and fresh are the same floats.
      if (directionsStart !== startMilli) {
        directionsKnown.fill(0);
        directionsStart = startMilli;
      }
      if (directionsKnown[spin] === 0) {
        computeDirection();
        directions[2 * spin] = motion[DX];
        directions[2 * spin + 1] = motion[DY];
        directionsKnown[spin] = 1;
      }
      motion[DX] = directions[2 * spin];
      motion[DY] = directions[2 * spin + 1];
    } else {
      computeDirection();
    }
    stepReady = false;
    poseMoved();
  }

  function setHeading(milli) {
    hm = normaliseHeading(milli);
    faceSpin(driveTrain.spinWheelDeg(normaliseHeading(hm - startMilli)));
  }

  function setPose({ x, y, heading }) {
    xi = Math.round(x * FIXED);
    yi = Math.round(y * FIXED);
    startMilli = normaliseHeading(Math.round(heading * MILLI));
    setHeading(startMilli);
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
   * Moves the body `wanted` cm along the physical heading (negative: backwards); stops at the first
   * wall. Returns MOVED | BUMPED | PRESSED bits (no allocation: the runner calls this every step):
   * BUMPED = a wall stopped it short; PRESSED = moving forwards, the front bumper is pressed at the end.
   */
  function travel(wanted) {
    // The common case, a plain step with nothing near: the precomputed displacement. It is the
    // very number the general path below would compute (same operations, same order).
    if (xi !== freeAtXi || yi !== freeAtYi) {
      freeHere = segments.nothingNear(xi * CM_PER_UNIT, yi * CM_PER_UNIT) && (otherCount === 0 || clearOfOthers(xi * CM_PER_UNIT, yi * CM_PER_UNIT));
      freeAtXi = xi;
      freeAtYi = yi;
    }
    if ((wanted === stepTravel || wanted === -stepTravel) && freeHere) {
      if (!stepReady) {
        stepMx = roundSymmetric(stepTravel * motion[DX] * FIXED);
        stepMy = roundSymmetric(stepTravel * motion[DY] * FIXED);
        stepReady = true;
      }
      xi += wanted < 0 ? -stepMx : stepMx;
      yi += wanted < 0 ? -stepMy : stepMy;
      motion[TRAVELLED] = wanted;
      poseMoved();
      return MOVED;
    }
    if (wanted === stuckWanted && xi === stuckXi && yi === stuckYi && motion[DX] === stuckDirX && motion[DY] === stuckDirY) {
      motion[TRAVELLED] = stuckTravel;
      return stuckCode;
    }
    const sign = wanted < 0 ? -1 : 1;
    const dx = motion[DX] * sign;
    const dy = motion[DY] * sign;
    const px = xi * CM_PER_UNIT;
    const py = yi * CM_PER_UNIT;
    const distance = Math.abs(wanted);
    const reach = sign > 0 ? distance + PRESS_LOOKAHEAD_CM : distance;
    const walls = segments.sweepCircle(px, py, dx, dy, radius, reach);
    const free = otherCount === 0 ? walls : Math.min(walls, sweepOthers(px, py, dx, dy, reach));
    const blocked = free < distance;
    const covered = blocked ? Math.max(0, free - SKIN_CM) : distance;
    const mx = roundSymmetric(covered * dx * FIXED);
    const my = roundSymmetric(covered * dy * FIXED);
    xi += mx;
    yi += my;
    motion[TRAVELLED] = covered * sign;
    if (mx !== 0 || my !== 0) poseMoved();
    // Blocked going forwards, the body rests SKIN_CM from the wall: inside the bumper's range.
    const pressed = sign > 0 && (blocked || (free < reach && bumped())) ? PRESSED : 0;
    const code = (mx !== 0 || my !== 0 ? MOVED : 0) | (blocked ? BUMPED : 0) | pressed;
    if (mx === 0 && my === 0) {
      stuckXi = xi;
      stuckYi = yi;
      stuckDirX = motion[DX];
      stuckDirY = motion[DY];
      stuckWanted = wanted;
      stuckCode = code;
      stuckTravel = motion[TRAVELLED];
    }
    return code;
  }

  /** A commanded move of cm: the whole wheel degrees it becomes (drive-train.js), with the profile's noise. */
  function drive(cm) {
    const wanted = cm === stepCm ? stepTravel : cm === -stepCm ? -stepTravel : driveTrain.straightCm(cm);
    return travel(moveNoise > 0 ? wanted * (1 + jitter(moveNoise)) : wanted);
  }

  function advance(cm) {
    const code = drive(cm);
    return { moved: motion[TRAVELLED], bumped: (code & BUMPED) !== 0 };
  }

  /** `forward-until-bump`: one sweep up to maxCm (never further, as the profile bounds it). */
  function driveUntilBump(maxCm) {
    return drive(maxCm);
  }

  function rotate(deg) {
    setHeading(hm + Math.round((deg + jitter(noise.turnDeg)) * MILLI));
  }

  /**
   * The digital twin's motion (nxt-bridge/emulator/twin.js): the body turns by `spinDeg` spin
   * degrees of each wheel (right wheel forwards = positive = left turn), or drives by `wheelDeg`
   * degrees of both wheels, exactly (no rounding, no noise). The intended heading follows the
   * physical one to the nearest milli-degree.
   */
  function spinWheels(spinDeg) {
    faceSpin(spin + spinDeg);
    hm = normaliseHeading(Math.round(physicalHeading() * MILLI));
  }

  function driveWheels(wheelDeg) {
    return travel(driveTrain.cmOfWheelDeg(wheelDeg));
  }

  /** The motion state (position, intended heading, spin), to restore a motion segment's start. */
  function saveMotion() {
    return { xi, yi, hm, spin };
  }

  function restoreMotion(saved) {
    xi = saved.xi;
    yi = saved.yi;
    hm = saved.hm;
    if (saved.spin !== spin) faceSpin(saved.spin); // the twin restores every ms: skip the trigonometry
    else poseMoved();
  }

  /** The ultrasonic reading; `exact` leaves the noise out (and draws nothing from the generator). */
  function distanceCm(exact = false) {
    if (distanceCache < 0) {
      const ox = xi * CM_PER_UNIT + motion[DX] * profile.sensorOffsetCm;
      const oy = yi * CM_PER_UNIT + motion[DY] * profile.sensorOffsetCm;
      const wall = segments.castRay(ox, oy, motion[DX], motion[DY], profile.ultrasonicMaxCm);
      const hit = otherCount === 0 ? wall : Math.min(wall, rayOthers(ox, oy));
      distanceCache = hit === Infinity ? profile.ultrasonicMaxCm : Math.min(profile.ultrasonicMaxCm, Math.round(hit));
    }
    if (exact || noise.distanceCm <= 0) return distanceCache;
    return Math.max(0, Math.min(profile.ultrasonicMaxCm, Math.round(distanceCache + jitter(noise.distanceCm))));
  }

  function bumped() {
    const px = xi * CM_PER_UNIT;
    const py = yi * CM_PER_UNIT;
    return segments.sweepCircle(px, py, motion[DX], motion[DY], radius, BUMP_RANGE_CM) < BUMP_RANGE_CM
      || (otherCount > 0 && sweepOthers(px, py, motion[DX], motion[DY], BUMP_RANGE_CM) < BUMP_RANGE_CM);
  }

  /** The other robots' circles from now on (a Float64Array [x, y, radius, ...], count of them). */
  function setOthers(circles, count) {
    others = circles;
    otherCount = count;
    distanceCache = -1; // what the sensors saw and where the body was free no longer holds
    freeAtXi = NaN;
    stuckXi = NaN;
  }

  /** No other robot within a step's sweep of (px, py). */
  function clearOfOthers(px, py) {
    for (let k = 0; k < otherCount; k += 1) {
      const gap = Math.hypot(others[3 * k] - px, others[3 * k + 1] - py) - others[3 * k + 2];
      if (gap <= stepReach) return false;
    }
    return true;
  }

  /** How far the body at (px, py) travels along (dx, dy), up to dist, before touching another robot. */
  function sweepOthers(px, py, dx, dy, dist) {
    let best = dist;
    for (let k = 0; k < otherCount; k += 1) {
      const fx = px - others[3 * k];
      const fy = py - others[3 * k + 1];
      const reach = radius + others[3 * k + 2];
      const b = fx * dx + fy * dy; // negative: heading towards it
      const c = fx * fx + fy * fy - reach * reach;
      if (c <= 0) {
        if (b < 0) return 0; // touching already and pushing in
        continue;
      }
      const disc = b * b - c;
      if (b >= 0 || disc < 0) continue;
      const t = -b - Math.sqrt(disc);
      if (t < best) best = t;
    }
    return best;
  }

  /** The nearest other robot along the ultrasonic beam from (ox, oy), or Infinity. */
  function rayOthers(ox, oy) {
    let best = Infinity;
    for (let k = 0; k < otherCount; k += 1) {
      const fx = ox - others[3 * k];
      const fy = oy - others[3 * k + 1];
      const r = others[3 * k + 2];
      const b = fx * motion[DX] + fy * motion[DY];
      const c = fx * fx + fy * fy - r * r;
      if (c <= 0) return 0; // the sensor is inside the other body
      const disc = b * b - c;
      if (b >= 0 || disc < 0) continue;
      const t = -b - Math.sqrt(disc);
      if (t < best) best = t;
    }
    return best;
  }

  /** Palette index under the sensor spot, or `lookAhead` cm further along the heading. */
  function paletteIndexAt(lookAhead) {
    const reach = profile.sensorOffsetCm + lookAhead;
    return floor.colourAt(xi * CM_PER_UNIT + motion[DX] * reach, yi * CM_PER_UNIT + motion[DY] * reach);
  }

  function paletteUnder() {
    if (underIndex < 0) underIndex = paletteIndexAt(0);
    return underIndex;
  }

  function paletteAhead() {
    if (aheadIndex < 0) aheadIndex = paletteIndexAt(profile.stepLengthCm);
    return aheadIndex;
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
    const index = paletteAhead();
    if (noise.colourRgb > 0) return classifier.matches(noisyReading(index), target);
    return matchRow(target)[index] === 1;
  }

  /** For each palette index, whether its noise-free reading matches the target colour. */
  function matchRow(target) {
    for (let k = 0; k < RECENT_TARGETS; k += 1) if (recentTargets[k] === target) return recentRows[k];
    let row = matchCache.get(target);
    if (!row) {
      row = Uint8Array.from(readings, (rgb) => (classifier.matches(rgb, target) ? 1 : 0));
      matchCache.set(target, row);
    }
    recentTargets[recentNext] = target;
    recentRows[recentNext] = row;
    recentNext = (recentNext + 1) % RECENT_TARGETS;
    return row;
  }

  function colourName() {
    const index = paletteUnder();
    return noise.colourRgb > 0 ? classifier.classify(noisyReading(index)) : paletteNames[index];
  }

  /** `colour-number`: NetLogo's approximate-rgb of the reading under the sensor (listing 5.8). */
  function colourNumber() {
    const rgb = noisyReading(paletteUnder());
    return approximateRgb(rgb[0], rgb[1], rgb[2]);
  }

  function goalReached() {
    return arena.goal !== null && insideShape(arena.goal, xi * CM_PER_UNIT, yi * CM_PER_UNIT);
  }

  /** Adds one visit to the cell under the body centre and returns that cell's index. */
  function markVisit() {
    if (xi !== cellAtXi || yi !== cellAtYi) {
      const c = Math.min(visitCols - 1, Math.max(0, Math.floor(xi * CM_PER_UNIT / cellSize)));
      const r = Math.min(visitRows - 1, Math.max(0, Math.floor(yi * CM_PER_UNIT / cellSize)));
      cell = r * visitCols + c;
      cellAtXi = xi;
      cellAtYi = yi;
    }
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
    /** Where the robot is and faces (the physical heading, whole spin degrees from the start heading). */
    get pose() { return { x: xi * CM_PER_UNIT, y: yi * CM_PER_UNIT, heading: physicalHeading() }; },
    set pose(pose) { setPose(pose); },
    /** The pose as exact integers (fixed-point, intended heading), for equality tests. */
    poseKey: () => [xi, yi, hm],
    /** The same, written into out[0..2] (no allocation, for the cycle detector). */
    readPoseKey(out) { out[0] = xi; out[1] = yi; out[2] = hm; },
    /** Whether the pose key is key[0..2] (the cycle detector's test every step, nothing written). */
    poseKeyIs(key) { return xi === key[0] && yi === key[1] && hm === key[2]; },
    advance,
    drive,
    driveUntilBump,
    rotate,
    spinWheels,
    driveWheels,
    saveMotion,
    restoreMotion,
    driveTrain,
    setOthers,
    reset,
    distanceCm,
    bumped,
    colourAheadMatches,
    colourName,
    colourNumber,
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
    syncBody() { placeRobot(matter.robot, xi * CM_PER_UNIT, yi * CM_PER_UNIT, physicalHeading()); return matter.robot; },
  };
}

module.exports = { createContinuousWorld, FIXED };
