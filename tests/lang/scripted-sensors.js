'use strict';
// A deterministic fake robot for language tests: sensor answers follow fixed scripts that move
// on one entry per action, as a real world changes only when the robot acts.

const SCRIPTS = {
  'obstacle-ahead?': [0, 0, 1, 0, 1, 1, 0, 0, 0, 1, 0],
  'bumped?': [0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 1],
  'moving?': [1, 0],
  'food-ahead?': [0, 1, 0, 0, 1],
  'goal-reached?': [0],
  distance: [50, 30, 8, 20, 5, 255, 40],
  colour: ['green', 'green', 'white', 'green', 'red', 'grey', 'green', 'blue', 'white', 'yellow', 'green', 'black'],
};

function scriptedSensors() {
  let step = 0;
  const at = (script) => script[step % script.length];
  const asked = [];
  function sense(name, arg) {
    asked.push(arg === undefined ? name : `${name} ${arg}`);
    if (name === 'colour-ahead?') return at(SCRIPTS.colour) === arg;
    const script = SCRIPTS[name];
    if (!script) throw new Error(`no script for sensor '${name}'`);
    const value = at(script);
    return typeof value === 'number' && name.endsWith('?') ? value === 1 : value;
  }
  return { sense, asked, advance: () => { step++; } };
}

/** The first `n` actions of a compiled program against the scripted sensors, one line each. */
function scriptedRun(createMachine, compiled, n, random) {
  const robot = scriptedSensors();
  const machine = createMachine(compiled, { sense: robot.sense, random });
  const lines = [];
  for (let step = 1; step <= n; step++) {
    const action = machine.next();
    const where = action.node && action.node.loc ? `@${action.node.loc.line}:${action.node.loc.col}` : `@${action.node.type}`;
    lines.push([step, action.name, action.arg === undefined ? null : action.arg, where].filter((x) => x !== null).join(' '));
    robot.advance();
  }
  return lines;
}

module.exports = { scriptedSensors, scriptedRun };
