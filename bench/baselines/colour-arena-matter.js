'use strict';
// Baseline for the colour-arena benchmark (not product code): the straightforward way to run the
// same episodes with matter-js. The robot is a matter-js circle driven by the engine: a move is
// SUBSTEPS engine updates at a velocity of 1/SUBSTEPS step each; the first update after which the
// engine reports a contact is undone and ends the move (blocked; going forwards, the bumper is
// pressed), since the engine would otherwise slide the body along the wall; the colour sensor
// asks Query.point which region bodies cover its spot (the last painted wins); the ultrasonic
// sensor bisects the range with Query.ray. The robot model is the product's (profile, whole
// wheel degrees of drive-train.js, the colour calibration), so both run the same episodes;
// tests/bench/baselines.test.js checks that they count the same within a stated tolerance.
const Matter = require('matter-js');
const { runProgram } = require('../../sim/run-program');
const { checkPrimitiveMap } = require('../../lang/robot-contract');
const { createMatterArena } = require('../../sim/matter-bodies');
const { createDriveTrain } = require('../../sim/drive-train');
const { readingOf, createColourClassifier } = require('../../sim/colour-sensor');
const { codelength } = require('../../sim/metrics');
const { makeProfile } = require('../../sim/profile');

const TICK_MS = 1000 / 60; // matter-js's base time step: a velocity of v moves the body v per update
const RAY_RESOLUTION_CM = 0.05;
const SUBSTEPS = 10; // 0.5 cm each: a blocked robot ends within 0.5 cm of the wall

function createMatterEvaluator({ arena, profile = makeProfile(), steps = 300, seed = 0 }) {
  const start = arena.start[seed % arena.start.length];
  const { engine, robot, statics } = createMatterArena(arena, profile, start);
  Matter.Body.setInertia(robot, Infinity); // the wheels keep the heading: contacts must not spin the body
  robot.restitution = 0;
  const visible = statics.filter((s) => s.visible).map((s) => s.body);
  const regions = arena.regions.map((r) => Matter.Bodies.rectangle(r.x + r.w / 2, r.y + r.h / 2, r.w, r.h, { isStatic: true }));
  const classifier = createColourClassifier(profile);
  const floorReading = readingOf(arena.floor, profile);
  const outsideReading = readingOf(arena.boundary ? arena.boundary.colour : arena.floor, profile);
  const regionReadings = arena.regions.map((r) => readingOf(r.colour, profile));
  const driveTrain = createDriveTrain(profile);
  const stepCm = driveTrain.straightCm(profile.stepLengthCm);
  const cols = Math.ceil(arena.width / arena.cellSize);
  const rows = Math.ceil(arena.height / arena.cellSize);

  const counts = new Uint32Array(cols * rows);
  let turnMilli = 0; // the intended turn since the start heading
  let heading = start.heading;
  let moving = false;
  const direction = () => {
    const rad = (heading * Math.PI) / 180;
    return { x: Math.cos(rad), y: -Math.sin(rad) };
  };
  const spot = (ahead) => {
    const d = direction();
    const reach = profile.sensorOffsetCm + ahead;
    // The sensor reads the 1 cm patch under its spot, as the product's does.
    return { x: Math.floor(robot.position.x + d.x * reach) + 0.5, y: Math.floor(robot.position.y + d.y * reach) + 0.5 };
  };
  const readingAt = (point) => {
    if (point.x < 0 || point.y < 0 || point.x > arena.width || point.y > arena.height) return outsideReading;
    const under = Matter.Query.point(regions, point);
    return under.length === 0 ? floorReading : regionReadings[regions.indexOf(under[under.length - 1])];
  };
  const distanceCm = () => {
    const d = direction();
    const from = { x: robot.position.x + d.x * profile.sensorOffsetCm, y: robot.position.y + d.y * profile.sensorOffsetCm };
    const at = (t) => ({ x: from.x + d.x * t, y: from.y + d.y * t });
    const max = profile.ultrasonicMaxCm;
    if (Matter.Query.ray(visible, from, at(max)).length === 0) return max;
    let lo = 0;
    let hi = max;
    while (hi - lo > RAY_RESOLUTION_CM) {
      const mid = (lo + hi) / 2;
      if (Matter.Query.ray(visible, from, at(mid)).length > 0) hi = mid; else lo = mid;
    }
    return Math.round(hi);
  };
  const touching = () => engine.pairs.list.some((pair) => pair.isActive && (pair.bodyA === robot || pair.bodyB === robot));
  function drive(sign) {
    const d = direction();
    const v = { x: (d.x * stepCm * sign) / SUBSTEPS, y: (d.y * stepCm * sign) / SUBSTEPS };
    let blocked = false;
    for (let k = 0; k < SUBSTEPS && !blocked; k += 1) {
      const before = { x: robot.position.x, y: robot.position.y };
      Matter.Body.setVelocity(robot, v);
      Matter.Engine.update(engine, TICK_MS);
      blocked = touching();
      if (blocked) Matter.Body.setPosition(robot, before);
    }
    Matter.Body.setVelocity(robot, { x: 0, y: 0 });
    const pressed = sign > 0 && blocked;
    moving = !pressed;
    return pressed;
  }
  function turn(deg) {
    const angle = deg === undefined ? profile.turnAngleDeg : Number(deg);
    turnMilli += Math.round(angle * 1000);
    heading = start.heading + driveTrain.turnDegOfSpin(driveTrain.spinWheelDeg(turnMilli));
    moving = false;
    return false;
  }
  const still = () => {
    moving = false;
    return false;
  };
  const unused = (name) => () => { throw new Error(`the matter-js baseline has no '${name}'`); };
  // The same loop as the product's (sim/run-program.js), over this robot.
  const baselineRobot = {
    primitives: checkPrimitiveMap({
      forward: () => drive(1),
      backward: () => drive(-1),
      left: (deg) => turn(deg),
      right: (deg) => turn(deg === undefined ? -profile.turnAngleDeg : -Number(deg)),
      'turn-around': () => turn(180),
      stop: still,
      'forward-until-bump': unused('forward-until-bump'),
      wait: still,
      beep: still,
      terminate: still,
      'obstacle-ahead?': () => distanceCm() < profile.obstacleThresholdCm,
      'bumped?': unused('bumped?'),
      distance: distanceCm,
      'colour-ahead?': (target) => classifier.matches(readingAt(spot(profile.stepLengthCm)), target),
      colour: () => classifier.classify(readingAt(spot(0))),
      'moving?': () => moving,
      heading: unused('heading'),
      tacho: unused('tacho'),
      'error?': () => false,
      'food-ahead?': () => false,
      'goal-reached?': () => false, // the colour arena has no goal
      'colour-number': unused('colour-number'),
    }, 'the matter-js baseline'),
    idle: still,
    visits: { counts },
    markVisit() {
      const c = Math.min(cols - 1, Math.max(0, Math.floor(robot.position.x / arena.cellSize)));
      const r = Math.min(rows - 1, Math.max(0, Math.floor(robot.position.y / arena.cellSize)));
      counts[r * cols + c] += 1;
      return r * cols + c;
    },
  };
  function evaluate(compiled) {
    counts.fill(0);
    turnMilli = 0;
    heading = start.heading;
    moving = false;
    Matter.Body.setPosition(robot, { x: start.x, y: start.y });
    Matter.Body.setVelocity(robot, { x: 0, y: 0 });
    const { moves, turns, obstaclesDetected, bumps } = runProgram(compiled, baselineRobot, { steps, seed });
    return { moves, turns, obstaclesDetected, bumps, codelength: codelength(counts) };
  }
  evaluate.primitives = baselineRobot.primitives; // for the contract test (tests/lang/robot-contract.test.js)
  return evaluate;
}

module.exports = { createMatterEvaluator };
