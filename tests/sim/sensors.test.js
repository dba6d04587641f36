'use strict';
const { validateArena } = require('../../sim/arenas');
const { createWorld } = require('../../sim/world');
const { makeProfile } = require('../../sim/profile');
const { createDriveTrain } = require('../../sim/drive-train');
const { MOVED, BUMPED, PRESSED } = require('../../sim/motion-codes');

const STEP_CM = createDriveTrain(makeProfile()).straightCm(5); // 143 whole wheel degrees: 4.9916 cm

// A 200 × 100 box: a wall whose left face is at x = 150, a patch of floor colours, a goal.
function boxArena(overrides = {}) {
  return validateArena({
    format: 'evobot-arena', version: 1, name: 'box', kind: 'continuous', width: 200, height: 100, cellSize: 10,
    boundary: { colour: 'red' },
    walls: [{ shape: 'rect', x: 150, y: 0, w: 10, h: 100 }],
    regions: [
      { shape: 'rect', x: 40, y: 0, w: 20, h: 50, colour: '#d7322a' }, // red + (0, 0, 1): within ±30 of red
      { shape: 'rect', x: 60, y: 0, w: 20, h: 50, colour: '#d7503c' }, // green channel 30 off, blue 19 off
      { shape: 'rect', x: 80, y: 0, w: 20, h: 50, colour: '#d7553c' }, // green channel 35 off: not red
    ],
    goal: { shape: 'rect', x: 0, y: 80, w: 20, h: 20 },
    start: [{ x: 20, y: 25, heading: 0 }],
    ...overrides,
  }, 'box.json');
}

describe('ultrasonic distance: a ray against the geometry', () => {
  test('measures from the sensor (8 cm ahead of the centre) to the wall face, in whole cm', () => {
    const world = createWorld(boxArena());
    world.pose = { x: 20, y: 25, heading: 0 };
    expect(world.distanceCm()).toBe(150 - 28);
    world.pose = { x: 100.4, y: 25, heading: 0 };
    expect(world.distanceCm()).toBe(42); // 150 − 108.4 = 41.6, rounded
  });

  test('at an angle the ray is longer by 1/cos', () => {
    const world = createWorld(boxArena());
    world.pose = { x: 100, y: 50, heading: 60 };
    // sensor at (104, 43.07); it meets x = 150 after 46 / cos(60°) = 92 cm, before the top edge? no:
    // the top wall (y = 0) is 43.07 / sin(60°) = 49.7 cm away, so that is what it sees.
    expect(world.distanceCm()).toBe(50);
  });

  test('255 when nothing is in range; an open edge is invisible to the sensor', () => {
    const open = createWorld(boxArena({ boundary: null, walls: [], width: 400 }));
    open.pose = { x: 20, y: 25, heading: 180 };
    expect(open.distanceCm()).toBe(255);
    const far = createWorld(validateArena({ ...JSON.parse(JSON.stringify(boxArena())), walls: [], width: 400 }));
    far.pose = { x: 20, y: 25, heading: 0 };
    expect(far.distanceCm()).toBe(255); // the far wall is 372 cm away: beyond the sensor's range
  });
});

describe('motion, bump and goal', () => {
  test('a blocked move stops short of the wall and presses the bumper; turning away releases it', () => {
    const world = createWorld(boxArena());
    world.pose = { x: 130, y: 25, heading: 0 };
    expect(world.bumped()).toBe(false);
    const result = world.advance(20);
    expect(result.bumped).toBe(true);
    expect(world.pose.x).toBeLessThan(150 - 8);
    expect(world.pose.x).toBeGreaterThan(150 - 8 - 0.1);
    expect(world.bumped()).toBe(true);
    expect(world.distanceCm()).toBe(0);
    world.rotate(180);
    expect(world.bumped()).toBe(false);
    expect(world.advance(5)).toEqual({ moved: STEP_CM, bumped: false });
  });

  test('a bump is what the front bumper feels: a blocked backward move is none', () => {
    const world = createWorld(boxArena());
    world.pose = { x: 130, y: 25, heading: 180 };
    expect(world.drive(-20)).toBe(MOVED | BUMPED); // backing into the wall at x = 150
    expect(world.bumped()).toBe(false);
    world.pose = { x: 130, y: 25, heading: 0 };
    expect(world.drive(20)).toBe(MOVED | BUMPED | PRESSED);
  });

  test('a free forward move that ends within 1/32 cm of a wall presses the bumper', () => {
    const world = createWorld(boxArena());
    world.pose = { x: 150 - 8 - STEP_CM - 0.01, y: 25, heading: 0 };
    expect(world.drive(5)).toBe(MOVED | PRESSED);
    expect(world.bumped()).toBe(true);
    world.pose = { x: 150 - 8 - STEP_CM - 0.1, y: 25, heading: 0 };
    expect(world.drive(5)).toBe(MOVED);
    expect(world.bumped()).toBe(false);
  });

  test('the body is a circle: grazing a wall end with its side blocks it', () => {
    const world = createWorld(boxArena({ walls: [{ shape: 'rect', x: 150, y: 0, w: 10, h: 30 }] }));
    world.pose = { x: 100, y: 36, heading: 0 }; // centre 6 cm below the wall's end, radius 8
    expect(world.distanceCm()).toBe(200 - 108); // the centre ray passes the wall's end to the boundary…
    world.pose = { x: 100, y: 30.4, heading: 0 };
    expect(world.distanceCm()).toBe(150 - 108); // the beam's 0.5 cm half-width still meets the wall's end
    world.pose = { x: 100, y: 36, heading: 0 };
    expect(world.advance(100).bumped).toBe(true); // …but the body does not
    expect(world.pose.x).toBeLessThan(150);
  });

  test('forward then backward returns exactly to the same pose at any heading', () => {
    const world = createWorld(boxArena());
    world.pose = { x: 70, y: 60, heading: 75 };
    const before = world.poseKey();
    world.advance(5);
    world.advance(-5);
    expect(world.poseKey()).toEqual(before);
    for (let i = 0; i < 24; i += 1) world.rotate(15);
    expect(world.poseKey()).toEqual(before);
  });

  test('goal reached when the centre is inside the goal region', () => {
    const world = createWorld(boxArena());
    world.pose = { x: 10, y: 70, heading: 270 };
    expect(world.goalReached()).toBe(false);
    world.advance(15);
    expect(world.goalReached()).toBe(true);
    expect(world.sense().goalReached).toBe(true);
  });

  test('the matter-js robot body follows the pose when synced', () => {
    const world = createWorld(boxArena());
    world.pose = { x: 33, y: 44, heading: 90 };
    const body = world.syncBody();
    expect(body.position).toEqual({ x: 33, y: 44 });
    expect(body.circleRadius).toBe(8);
  });
});

describe('colour sensor: calibration table and tolerance', () => {
  // colour-ahead? reads one step (5 cm) past the sensor spot, i.e. 13 cm ahead of the centre.
  const lookAt = (world, x) => { world.pose = { x: x - 13, y: 25, heading: 0 }; };

  test('an exact table colour and one within ±30 on every channel both match', () => {
    const world = createWorld(boxArena());
    lookAt(world, 45);
    expect(world.colourAheadMatches('red')).toBe(true);
    lookAt(world, 65);
    expect(world.colourAheadMatches('red')).toBe(true); // 30 off: the edge of the tolerance
    expect(world.colourAheadMatches('orange')).toBe(false);
    lookAt(world, 85);
    expect(world.colourAheadMatches('red')).toBe(false); // 35 off
    expect(world.colourAheadMatches(15)).toBe(false);
  });

  test('NetLogo numbers name colours: 15 is red, 9.9 white, 17 a red shade', () => {
    const world = createWorld(boxArena());
    lookAt(world, 45);
    expect(world.colourAheadMatches(15)).toBe(true);
    expect(world.colourAheadMatches(17)).toBe(true);
    lookAt(world, 20);
    expect(world.colourAheadMatches(9.9)).toBe(true);
    expect(world.colourAheadMatches('white')).toBe(true);
  });

  test('walls and the boundary have colours too: the red boundary is seen ahead before the bump', () => {
    const world = createWorld(boxArena({ walls: [] }));
    world.pose = { x: 190, y: 25, heading: 0 };
    expect(world.colourAheadMatches('red')).toBe(true);
    expect(world.sense().colourAhead.name).toBe('red');
    expect(world.sense().colour.name).toBe('white');
  });

  test('a wider tolerance in the profile widens the match; the reported name is the nearest entry', () => {
    const world = createWorld(boxArena(), makeProfile({ colourToleranceRgb: 40 }));
    lookAt(world, 85);
    expect(world.colourAheadMatches('red')).toBe(true);
    world.pose = { x: 85 - 8, y: 25, heading: 0 };
    expect(world.colourName()).toBe('red');
    const strict = createWorld(boxArena());
    strict.pose = { x: 85 - 8, y: 25, heading: 0 };
    expect(strict.colourName()).toBe('unknown');
  });
});

describe('seeded noise (off by default)', () => {
  test('noise changes readings, and the same seed gives the same readings', () => {
    const profile = makeProfile({ noise: { distanceCm: 3, colourRgb: 0, moveFraction: 0.1, turnDeg: 2 } });
    const readings = (seed) => {
      const world = createWorld(boxArena(), profile, { seed });
      const out = [];
      for (let i = 0; i < 10; i += 1) { world.advance(5); world.rotate(10); out.push(world.distanceCm(), ...world.poseKey()); }
      return out;
    };
    expect(readings(7)).toEqual(readings(7));
    expect(readings(7)).not.toEqual(readings(8));
    const quiet = createWorld(boxArena(), makeProfile(), { seed: 7 });
    quiet.advance(5);
    expect(quiet.pose.x).toBe(20 + Math.round(STEP_CM * 1024) / 1024);
  });
});
