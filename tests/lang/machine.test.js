'use strict';
const { parse, compile, createMachine, LangError, MAX_CALL_DEPTH } = require('../../lang');
const { createRandom } = require('../../lang/testing/random-ast');
const { ACTION_NAMES } = require('../../lang/primitives');

// A robot whose sensors answer from a table (functions of the call number, or constants).
function robot(answers = {}) {
  const asked = [];
  const sense = (name, arg) => {
    asked.push(arg === undefined ? name : `${name} ${arg}`);
    const answer = answers[name];
    return typeof answer === 'function' ? answer(arg) : answer === undefined ? false : answer;
  };
  return { sense, asked };
}

function machineFor(text, answers, random) {
  const sensors = robot(answers);
  return { machine: createMachine(compile(parse(text)), { sense: sensors.sense, random }), asked: sensors.asked };
}

function run(machine, n) {
  return Array.from({ length: n }, () => {
    const action = machine.next();
    return action.arg === undefined ? action.name : `${action.name} ${action.arg}`;
  });
}

describe('steps', () => {
  test('one action per next(); the program starts over after its last statement', () => {
    const { machine } = machineFor('forward left 30 right');
    expect(run(machine, 7)).toEqual(['forward', 'left 30', 'right', 'forward', 'left 30', 'right', 'forward']);
  });

  test('sensing costs no step: a pass that only senses and decides costs one idle step', () => {
    const { machine, asked } = machineFor('if bumped? [ backward ]', { 'bumped?': false });
    const action = machine.next();
    expect(action.name).toBe('idle');
    expect(action.node.type).toBe('Program');
    expect(run(machine, 2)).toEqual(['idle', 'idle']);
    expect(asked).toEqual(['bumped?', 'bumped?', 'bumped?']);
  });

  test('an empty program idles forever', () => {
    expect(run(machineFor('').machine, 3)).toEqual(['idle', 'idle', 'idle']);
  });

  test('a loop iteration without an action costs an idle step attributed to the loop', () => {
    const { machine } = machineFor('forever [ set x :x + 1 ]');
    const first = machine.next();
    expect(first.name).toBe('idle');
    expect(first.node.type).toBe('Forever');
    expect(run(machine, 3)).toEqual(['idle', 'idle', 'idle']);
  });

  test('loop iterations with an action cost nothing extra; nested loops idle once per inner iteration', () => {
    expect(run(machineFor('repeat 2 [ forward ] left').machine, 6)).toEqual(['forward', 'forward', 'left', 'forward', 'forward', 'left']);
    // The inner loop idles once per iteration; the outer iteration has then "acted" through it.
    expect(run(machineFor('repeat 2 [ repeat 2 [ set x 1 ] ] beep').machine, 5)).toEqual(['idle', 'idle', 'idle', 'idle', 'beep']);
  });

  test('repeat counts are whole numbers; zero or negative runs no iteration', () => {
    expect(run(machineFor('repeat 2.7 [ forward ] beep').machine, 3)).toEqual(['forward', 'forward', 'beep']);
    expect(run(machineFor('repeat -3 [ forward ] beep').machine, 2)).toEqual(['beep', 'beep']);
  });

  test('while re-tests its condition before every iteration', () => {
    let distance = 0;
    const { machine } = machineFor('while distance < 3 [ backward ] beep', { distance: () => distance++ });
    expect(run(machine, 4)).toEqual(['backward', 'backward', 'backward', 'beep']);
  });

  test('ifelse follows the sensor, NetLogo colour numbers reach sense() as names', () => {
    const { machine, asked } = machineFor('ifelse colour-ahead? 57 [ left 75 ] [ forward ]', { 'colour-ahead?': (c) => c === 'green' });
    expect(run(machine, 1)).toEqual(['left 75']);
    expect(asked).toEqual(['colour-ahead? green']);
  });

  test('colour values: a remembered colour can be asked for again', () => {
    const { machine, asked } = machineFor('set home colour if colour-ahead? :home [ forward ] if colour = red [ beep ]',
      { colour: 'red', 'colour-ahead?': (c) => c === 'red' });
    expect(run(machine, 2)).toEqual(['forward', 'beep']);
    expect(asked.slice(0, 3)).toEqual(['colour', 'colour-ahead? red', 'colour']);
  });

  test('an optional argument left out reaches the robot as undefined; computed arguments are numbers', () => {
    const { machine } = machineFor('set a 10 left right :a * 2 wait 100 / 0');
    const lefts = machine.next();
    expect(lefts).toMatchObject({ name: 'left', arg: undefined });
    expect(machine.next()).toMatchObject({ name: 'right', arg: 20 });
    expect(machine.next()).toMatchObject({ name: 'wait', arg: 0 }); // division by zero gives 0
  });

  test('actions report the AST node that made them (loc from text, id from blocks)', () => {
    const program = parse('forward\n  left 5');
    const machine = createMachine(compile(program), { sense: () => false });
    expect(machine.next().node).toBe(program.body[0]);
    expect(machine.next().node.loc).toEqual({ line: 2, col: 3 });
    const fromBlocks = { type: 'Program', procedures: [], body: [{ type: 'Action', name: 'beep', id: 'block-7' }] };
    expect(createMachine(compile(fromBlocks), { sense: () => false }).next().node.id).toBe('block-7');
  });

  test('and/or short-circuit: the right side is not sensed when the left decides', () => {
    const { machine, asked } = machineFor('if bumped? and moving? [ beep ] if obstacle-ahead? or moving? [ left ]', { 'bumped?': false, 'obstacle-ahead?': true });
    expect(run(machine, 1)).toEqual(['left']);
    expect(asked).toEqual(['bumped?', 'obstacle-ahead?']);
  });

  test('arithmetic, comparison and logic', () => {
    const { machine } = machineFor([
      'if 1 + 2 * 3 = 7 [ left 1 ]', 'if 7 - 2 - 1 = 4 [ left 2 ]', 'if 9 / 3 >= 3 and 2 != 3 [ left 3 ]',
      'if not (1 > 2) or false [ left 4 ]', 'if true = (2 <= 2) [ left 5 ]', 'if :never-set = 0 [ left 6 ]',
    ].join('\n'));
    expect(run(machine, 6)).toEqual(['left 1', 'left 2', 'left 3', 'left 4', 'left 5', 'left 6']);
  });

  test('random uses the supplied generator and gives whole numbers below its bound', () => {
    const values = [0, 0.5, 0.99];
    let k = 0;
    const { machine } = machineFor('left random 10', {}, () => values[k++]);
    expect(run(machine, 3)).toEqual(['left 0', 'left 5', 'left 9']);
  });

  test('random without a generator is a clear error', () => {
    expect(() => machineFor('left random 10').machine.next()).toThrow(/uses 'random' but the machine was given no random\(\)/);
  });

  test('reset starts over with variables cleared', () => {
    const { machine } = machineFor('set n :n + 1 left :n');
    expect(run(machine, 2)).toEqual(['left 1', 'left 2']);
    machine.reset();
    expect(run(machine, 1)).toEqual(['left 1']);
  });

  test('variables() shows the global variables by name, not loop counters or parameters', () => {
    const { machine } = machineFor('to f :p\n  set seen :p\nend\nset n :n + 1 set home colour repeat 2 [ f 7 forward ]', { colour: 'green' });
    run(machine, 1);
    expect(machine.variables()).toEqual({ n: 1, home: 55, seen: 7 });
  });
});

describe('procedures', () => {
  test('parameters are local; other variables are global', () => {
    const text = 'to turn :angle\n  set angle :angle + 1\n  set total :total + :angle\n  left :angle\nend\nset angle 100\nturn 10 right :angle left :total';
    expect(run(machineFor(text).machine, 3)).toEqual(['left 11', 'right 100', 'left 11']);
  });

  test('recursion is bounded by a clear runtime error at the call', () => {
    const text = 'to down :n\n  if :n > 0 [ down :n - 1 ]\n  forward\nend\ndown 100';
    let err;
    try {
      machineFor(text).machine.next();
    } catch (e) {
      err = e;
    }
    expect(err).toBeInstanceOf(LangError);
    expect(err.userFacing).toBe(true);
    expect(err.loc).toEqual({ line: 2, col: 15 });
    expect(err.message).toMatch(new RegExp(`procedure 'down' called more than ${MAX_CALL_DEPTH} levels deep`));
  });

  test('a runtime error names the source file given to parse', () => {
    const machine = createMachine(compile(parse('to spin\n  spin\nend\nspin', { source: 'spin.txt' })), { sense: () => false });
    expect(() => machine.next()).toThrow(/^spin\.txt: line 2, col 3: procedure 'spin' called more than/);
  });

  test('recursion within the limit works', () => {
    const text = 'to down :n\n  if :n > 0 [ left :n down :n - 1 ]\nend\ndown 3 beep';
    expect(run(machineFor(text).machine, 5)).toEqual(['left 3', 'left 2', 'left 1', 'beep', 'left 3']);
  });

  test('an exponential call tree without actions still yields idle steps instead of hanging', () => {
    const text = 'to tree :n\n  if :n > 0 [ tree :n - 1 tree :n - 1 ]\nend\ntree 40 beep';
    const { machine } = machineFor(text);
    const first = run(machine, 5);
    expect(first).toEqual(['idle', 'idle', 'idle', 'idle', 'idle']);
  });
});

describe('stateKey', () => {
  test('is the bare program counter for programs without variables, counters or calls', () => {
    const { machine } = machineFor('ifelse obstacle-ahead? [ right ] [ forward ] left');
    expect(typeof machine.stateKey()).toBe('number');
    const keys = [];
    for (let i = 0; i < 6; i++) {
      machine.next();
      keys.push(machine.stateKey());
    }
    expect(keys.slice(0, 2)).not.toEqual([keys[0], keys[0]]);
    expect(keys.slice(2, 4)).toEqual(keys.slice(0, 2)); // period 2: forward, left
  });

  test('repeat counters are part of the state: equal keys exactly at equal moments', () => {
    const { machine } = machineFor('repeat 3 [ forward ] left');
    const keys = [];
    for (let i = 0; i < 8; i++) {
      machine.next();
      keys.push(machine.stateKey());
    }
    expect(new Set(keys.slice(0, 4)).size).toBe(4); // three forwards at different counts, then left
    expect(keys.slice(4, 8)).toEqual(keys.slice(0, 4));
  });

  test('variables are part of the state', () => {
    const { machine } = machineFor('set n :n + 1 forward');
    machine.next();
    const first = machine.stateKey();
    machine.next();
    expect(machine.stateKey()).not.toEqual(first);
    const toggling = machineFor('set n 1 - :n forward').machine;
    const keys = [1, 2, 3].map(() => { toggling.next(); return toggling.stateKey(); });
    expect(keys[2]).toEqual(keys[0]);
    expect(keys[1]).not.toEqual(keys[0]);
  });

  test('the call stack is part of the state', () => {
    const text = 'to twice\n  step\n  step\nend\nto step\n  forward\nend\ntwice step';
    const { machine } = machineFor(text);
    const keys = [1, 2, 3, 4, 5, 6].map(() => { machine.next(); return machine.stateKey(); });
    expect(keys[0]).not.toEqual(keys[1]); // same `forward`, different return addresses
    expect(keys[1]).not.toEqual(keys[2]);
    expect(keys.slice(3)).toEqual(keys.slice(0, 3));
  });

  test('two machines of the same program in the same state have equal keys', () => {
    const compiled = compile(parse('repeat 2 [ left ] set x :x + 1 if :x > 3 [ set x 0 ] forward'));
    const a = createMachine(compiled, { sense: () => false });
    const b = createMachine(compiled, { sense: () => false });
    for (let i = 0; i < 7; i++) a.next();
    for (let i = 0; i < 7; i++) b.next();
    expect(a.stateKey()).toEqual(b.stateKey());
    b.next();
    expect(a.stateKey()).not.toEqual(b.stateKey());
  });
});

describe('robustness', () => {
  test('random programs run 300 steps of known actions without hanging', () => {
    const { randomProgram } = require('../../lang/testing/random-ast');
    for (let seed = 1; seed <= 200; seed++) {
      const rng = createRandom(seed);
      const machine = createMachine(compile(randomProgram(seed)), {
        sense: (name) => (name === 'colour' ? 'red' : name === 'distance' ? 40 : rng() < 0.5), random: rng,
      });
      try {
        const names = new Set();
        for (let step = 0; step < 300; step++) names.add(machine.next().name);
        for (const name of names) expect(['idle', ...ACTION_NAMES]).toContain(name);
      } catch (err) {
        expect(err).toBeInstanceOf(LangError); // only runaway recursion may stop a program
        expect(err.message).toMatch(/levels deep/);
      }
    }
  });
});

describe('reporterOf(name): reporters resolved once per machine', () => {
  test('gives the same run as sense(name, arg), asking for each reporter the program reads once', () => {
    const { randomProgram } = require('../../lang/testing/random-ast');
    for (let seed = 1; seed <= 60; seed++) {
      const compiled = compile(randomProgram(seed));
      const answer = (rng) => (name, arg) => (name === 'colour' ? 'red' : name === 'distance' ? 40 : arg === 'green' || rng() < 0.5);
      const bySense = createMachine(compiled, { sense: answer(createRandom(seed)), random: createRandom(seed + 1) });
      const senseOf = answer(createRandom(seed));
      const resolved = [];
      const bySensor = createMachine(compiled, {
        sense: () => { throw new Error('every reporter comes from reporterOf'); },
        reporterOf: (name) => {
          resolved.push(name);
          return (arg) => senseOf(name, arg);
        },
        random: createRandom(seed + 1),
      });
      expect(new Set(resolved).size).toBe(resolved.length);
      const steps = (machine) => {
        try {
          return run(machine, 200);
        } catch (err) {
          return err.message;
        }
      };
      expect(steps(bySensor)).toEqual(steps(bySense));
    }
  });

  test('a reporter reporterOf leaves out is sensed through sense(name, arg)', () => {
    const asked = [];
    const machine = createMachine(compile(parse('ifelse colour-ahead? green [ left ] [ forward ] ifelse bumped? [ right ] [ forward ]')), {
      sense: (name, arg) => { asked.push(`${name} ${arg}`); return true; },
      reporterOf: (name) => (name === 'bumped?' ? () => false : undefined),
    });
    expect(run(machine, 2)).toEqual(['left', 'forward']);
    expect(asked).toEqual(['colour-ahead? green']);
  });
});

describe('an asynchronous robot', () => {
  test('drives the same machine: await each action, refresh the sensor snapshot, call next() again', async () => {
    // A fake brick: actions take time; the wall is in front after two steps forward.
    let position = 0;
    let snapshot = { distance: 50 };
    const brick = {
      perform: (action) => new Promise((resolve) => setImmediate(() => {
        if (action.name === 'forward') position++;
        if (action.name === 'right') position = 0;
        resolve();
      })),
      readSensors: async () => ({ distance: position >= 2 ? 5 : 50 }),
    };
    const machine = createMachine(compile(parse('ifelse obstacle-ahead? [ right ] [ forward ]')), {
      sense: (name) => name === 'obstacle-ahead?' && snapshot.distance < 10, // synchronous, from the snapshot
    });
    const log = [];
    for (let step = 0; step < 6; step++) {
      const action = machine.next();
      log.push(action.name);
      await brick.perform(action);
      snapshot = await brick.readSensors();
    }
    expect(log).toEqual(['forward', 'forward', 'right', 'forward', 'forward', 'right']);
  });
});
