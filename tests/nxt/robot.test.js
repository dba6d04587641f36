'use strict';
// NxtRobot on an in-process emulated brick whose twin lives in a sim arena: every Table 3.1
// command, the tethered run against the simulator, safety on stop and disconnect.
const lang = require('../../lang');
const { runEpisode } = require('../../sim/episode');
const { createRig, BOX } = require('./support/twin-rig');
const { counters } = require('./support/same-outcome-programs');
const { NXTLOGO, parseCommandLine } = require('../../nxt-bridge/nxtlogo');
const { createDriveTrain, MILLI } = require('../../sim/drive-train');
const { ModuleId } = require('../../nxt-bridge/constants');

// The pty and emulator tests talk to a brick running on the wall clock: generous timeouts for loaded machines.
jest.setTimeout(30000);

const angleDiff = (a, b) => Math.abs(((a - b + 540) % 360) - 180);

let rig;
afterEach(async () => {
  if (rig) await rig.robot.terminate();
  rig = null;
});

describe('Table 3.1 commands', () => {
  test('forward, backward and turns move the twin by the profile step and angle', async () => {
    rig = await createRig();
    const { robot, world } = rig;
    await robot.forward();
    expect(world.pose.x).toBeCloseTo(55, 1);
    await robot.backward();
    expect(world.pose.x).toBeCloseTo(50, 1);
    await robot.turnLeft(90);
    expect(angleDiff(world.pose.heading, 90)).toBeLessThan(0.5);
    expect(angleDiff(await robot.angleData(), 90)).toBeLessThan(0.5);
    await robot.turnRight(45);
    expect(angleDiff(world.pose.heading, 45)).toBeLessThan(0.5);
    const tacho = await robot.tachoData();
    // 5 cm forward and back cancel; the spins leave the wheels ±(90−45)·W/D degrees apart.
    expect(tacho.right).toBeCloseTo(45 * (155 / 40), -1);
    expect(tacho.left).toBeCloseTo(-tacho.right, -1);
    expect(await robot.moving()).toBe(false);
  });

  test('forward-until-bump stops at the wall; bump-data, ultrasonic-data and colour-data read the arena', async () => {
    rig = await createRig();
    const { robot, world } = rig;
    expect(await robot.bumpData()).toBe(false);
    expect(await robot.ultrasonicData()).toBe(world.sense().distanceCm);
    await robot.forwardUntilBump();
    expect(await robot.bumpData()).toBe(true);
    expect(world.pose.x).toBeGreaterThan(190);
    expect(await robot.ultrasonicData()).toBe(world.sense().distanceCm);
    const colour = await robot.colourData();
    // The twin's colour sensor reads one step ahead (as the simulator's colour-ahead?): the red boundary.
    expect(colour).toMatchObject({ r: 215, g: 50, b: 41, name: 'red' });
    // Against the wall the wheels slip until the bumper is seen: odometry can only over-count.
    expect(robot.pose.x).toBeGreaterThan(world.pose.x - 0.5);
  });

  test('stop preempts a running move; get-errors pops errors; the table parses the thesis spellings', async () => {
    rig = await createRig({ speed: 5 });
    const { robot, world } = rig;
    const run = robot.forwardUntilBump();
    await rig.clock.sleep(150);
    await robot.stop();
    await expect(run).resolves.toEqual({ interrupted: true });
    const x = world.pose.x;
    expect(x).toBeGreaterThan(50);
    expect(x).toBeLessThan(150);
    await rig.clock.sleep(50);
    expect(world.pose.x).toBeCloseTo(x, 0); // coasting, not driving
    expect(robot.getErrors()).toBeNull();
    expect(NXTLOGO.map((c) => c.name)).toEqual(['connect', 'forward', 'forward-until-bump', 'backward', 'turn-left',
      'turn-right', 'stop', 'bump-data', 'colour-data', 'ultrasonic-data', 'angle-data', 'tacho-data', 'moving',
      'get-errors', 'terminate']);
    expect(parseCommandLine('nxtlogo:turn_left 30')).toMatchObject({ command: { name: 'turn-left' }, arg: 30 });
    expect(() => parseCommandLine('turn-left')).toThrow(/needs an angle in degrees/);
    expect(() => parseCommandLine('jump')).toThrow(/unknown command 'jump' \(expected one of: connect, forward/);
  });

  test('terminate coasts the motors and closes the link', async () => {
    rig = await createRig();
    const { robot, link } = rig;
    const events = [];
    robot.on('disconnected', (e) => events.push(e.reason));
    await robot.terminate();
    expect(link.closed).toBe('terminated');
    expect(events).toEqual(['terminated']);
    rig = null;
  });

  test('live monitors: sensor snapshots with the wheel counts and the pose while idle', async () => {
    rig = await createRig();
    await rig.robot.forward(); // 143 whole wheel degrees (5 cm asked, 4.99 cm driven)
    const seen = [];
    rig.robot.on('sensors', (s) => seen.push(s));
    rig.robot.startMonitoring(20);
    for (let i = 0; i < 200 && seen.length < 2; i++) await rig.clock.sleep(10);
    rig.robot.stopMonitoring();
    expect(seen[0]).toMatchObject({ bumped: false, distanceCm: rig.world.sense().distanceCm, goalReached: false });
    expect(seen[0].tacho).toEqual({ left: 143, right: 143 });
    expect(seen[0].pose.x).toBeCloseTo(rig.world.pose.x, 1);
    expect(seen[0].pose.y).toBeCloseTo(50, 5);
  });

  test('battery level is reported and warned about below the threshold', async () => {
    rig = await createRig({ firmware: { batteryMv: 6200 } });
    const b = await rig.robot.battery();
    expect(b).toEqual({ millivolts: 6200, low: true });
  });
});

describe('tethered runs', () => {
  test('the goal marker ends the run when the body centre enters the goal', async () => {
    rig = await createRig();
    const program = lang.parse('forward');
    const sim = runEpisode({ program, arena: rig.arena, profile: rig.profile, steps: 100 });
    const out = await rig.robot.run(program, { steps: 100 });
    expect(sim.goalReached).toBe(true);
    expect(out).toMatchObject({ goalReached: true, steps: sim.steps, moves: sim.moves });
  });

  test('a run reads after each step only the sensors its program senses (each reporter names its sensor)', async () => {
    rig = await createRig();
    const calls = [];
    const call = rig.link.call.bind(rig.link);
    const send = rig.link.send.bind(rig.link);
    rig.link.call = (command, params) => { calls.push([command, params]); return call(command, params); };
    rig.link.send = (command, params) => { calls.push([command, params]); return send(command, params); };
    // The colour sensor is read from the input module's IO map, the sonar over I2C (lsWrite).
    const runOf = async (text) => {
      calls.length = 0;
      await rig.robot.run(lang.parse(text), { steps: 3 });
      return {
        colour: calls.filter(([c, p]) => c === 'ioMapRead' && p.moduleId === ModuleId.INPUT).length,
        sonar: calls.filter(([c]) => c === 'lsWrite').length,
      };
    };
    const bySonar = await runOf('if distance < 5 [ beep ] left');
    expect(bySonar.colour).toBe(0);
    expect(bySonar.sonar).toBeGreaterThanOrEqual(4); // before the run and after each of its 3 steps
    expect(await runOf('if colour = red [ beep ] left')).toEqual({ colour: 4, sonar: 0 });
  });

  test('realistic brick: the wheels run on past each limit, yet every move ends on the drive train\'s counts, and a bump keeps the heading', async () => {
    rig = await createRig({ realistic: true });
    const { robot, world, profile } = rig;
    const train = createDriveTrain(profile);
    const step = train.straightWheelDeg(profile.stepLengthCm);
    const quarter = train.spinWheelDeg(90 * MILLI);
    for (let i = 0; i < 6; i++) await robot.forward();
    expect(await robot.tachoData()).toEqual({ left: 6 * step, right: 6 * step });
    expect(world.pose.heading).toBe(0);
    expect(Math.abs(world.pose.x - 50 - train.cmOfWheelDeg(6 * step))).toBeLessThan(0.1);
    await robot.turnLeft(90);
    expect(await robot.tachoData()).toEqual({ left: 6 * step - quarter, right: 6 * step + quarter });
    expect(world.pose.heading).toBeCloseTo(train.turnDegOfSpin(quarter), 9);
    // Into the wall: the bumper stops the pair with a coast, the wheels run on unequally against
    // it; the spin between them is put back, so the heading is still the drive train's.
    await robot.forwardUntilBump();
    expect(await robot.bumpData()).toBe(true);
    const t = await robot.tachoData();
    expect(t.right - t.left).toBe(2 * quarter);
    expect(world.pose.heading).toBeCloseTo(train.turnDegOfSpin(quarter), 9);
    await robot.backward();
    expect(await robot.tachoData()).toEqual({ left: t.left - step, right: t.right - step });
    await robot.turnLeft(90);
    await robot.turnLeft(90);
    await robot.turnLeft(90);
    expect(world.pose.heading).toBeCloseTo(0, 9);
  });

  // Tyres that grip: a wall that stops the body stops the wheels (the twin's stallAtWalls). A move
  // whose wheels stall ends there, motors coasting, as the simulator's body stops at the wall (before,
  // the bridge pushed on until its move timeout failed the run); the program goes on as in `evobot run`.
  test('realistic brick with wheels that stall at walls: a run that backs into a wall ends as `evobot run`, motors coasting', async () => {
    const program = lang.parse('backward');
    const steps = 20; // the box's left wall is 42 cm behind the start: the last 11 steps push it
    const sim = runEpisode({ program, arena: BOX, steps, cycleDetection: false });
    rig = await createRig({ realistic: true, twin: { stallAtWalls: true }, replyTimeoutMs: 10000, robot: { pollMs: 20 } });
    const { robot, world, profile } = rig;
    const out = await robot.run(program, { steps });
    expect(counters(out)).toEqual(counters(sim));
    const [x, y, heading] = sim.path[steps];
    expect(Math.hypot(world.pose.x - x, world.pose.y - y)).toBeLessThan(0.1);
    expect(angleDiff(world.pose.heading, heading)).toBeLessThan(1e-6);
    expect(robot.getErrors()).toBeNull();
    // The wheels stalled at the wall: they turned about the 42 cm to it, not the 20 steps' 100 cm.
    const train = createDriveTrain(profile);
    const t = await robot.tachoData();
    expect(t.left).toBe(t.right);
    expect(-t.left).toBeLessThan(train.straightWheelDeg(45));
    expect(-t.left).toBeGreaterThan(train.straightWheelDeg(40));
    expect(await robot.moving()).toBe(false);
  });

  test('a disconnect mid-run rejects the run with a clear error, reports it, and does not hang', async () => {
    rig = await createRig({ speed: 5 });
    const { robot, transport } = rig;
    const events = [];
    robot.on('disconnected', (e) => events.push(e.reason));
    const run = robot.run(lang.parse('forward right'), { steps: 300 });
    rig.clock.setTimeout(() => transport.close(), 200);
    await expect(run).rejects.toMatchObject({ code: 'CLOSED', userFacing: true });
    expect(events).toEqual(['closed']);
    await robot.terminate(); // nothing left to stop: must return at once
    rig = null;
  });
});
