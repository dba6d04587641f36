'use strict';
// Thesis Table 3.1: the NXTLogo commands and reporters, as one table the CLI, the app's robot
// panel and the blocks can all use. `connect` and `terminate` are the session's own.
const { NxtLinkError } = require('./errors');

const NXTLOGO = Object.freeze([
  { name: 'connect', arg: 'robot-name', kind: 'session', help: 'connects to the NXT with that brick name' },
  { name: 'forward', arg: null, kind: 'command', help: 'moves forward one step', run: (r) => r.forward() },
  { name: 'forward-until-bump', arg: null, kind: 'command', help: 'moves forward until the bumper is pressed', run: (r) => r.forwardUntilBump() },
  { name: 'backward', arg: null, kind: 'command', help: 'moves backward one step', run: (r) => r.backward() },
  { name: 'turn-left', arg: 'angle', kind: 'command', help: 'turns left by the angle (degrees)', run: (r, a) => r.turnLeft(a) },
  { name: 'turn-right', arg: 'angle', kind: 'command', help: 'turns right by the angle (degrees)', run: (r, a) => r.turnRight(a) },
  { name: 'stop', arg: null, kind: 'command', help: "stops the NXT's current action", run: (r) => r.stop() },
  { name: 'bump-data', arg: null, kind: 'reporter', help: 'touch sensor: true while pressed', run: (r) => r.bumpData() },
  { name: 'colour-data', arg: null, kind: 'reporter', help: 'colour sensor: number, name and RGB', run: (r) => r.colourData() },
  { name: 'ultrasonic-data', arg: null, kind: 'reporter', help: 'ultrasonic distance in cm (255: nothing)', run: (r) => r.ultrasonicData() },
  { name: 'angle-data', arg: null, kind: 'reporter', help: 'approximate heading from odometry (degrees)', run: (r) => r.angleData() },
  { name: 'tacho-data', arg: null, kind: 'reporter', help: 'wheel rotation counters (degrees)', run: (r) => r.tachoData() },
  { name: 'moving', arg: null, kind: 'reporter', help: 'whether the motors are running', run: (r) => r.moving() },
  { name: 'get-errors', arg: null, kind: 'reporter', help: 'pops the most recent error (or null)', run: (r) => r.getErrors() },
  { name: 'terminate', arg: null, kind: 'session', help: 'stops the motors and closes the connection', run: (r) => r.terminate() },
]);

const BY_NAME = new Map(NXTLOGO.map((c) => [c.name, c]));

/**
 * Parses one command line such as `turn-left 90` (an optional `nxtlogo:` prefix is accepted).
 * @returns {{command: object, arg: number|undefined}}
 */
function parseCommandLine(line) {
  const [word, ...rest] = line.trim().split(/\s+/);
  const name = word.toLowerCase().replace(/^nxtlogo:/, '').replace(/_/g, '-');
  const command = BY_NAME.get(name);
  if (!command) {
    throw new NxtLinkError(`unknown command '${word}' (expected one of: ${NXTLOGO.map((c) => c.name).join(', ')})`, 'BAD_COMMAND');
  }
  if (command.arg === 'angle') {
    const arg = Number(rest[0]);
    if (rest.length !== 1 || !Number.isFinite(arg)) {
      throw new NxtLinkError(`${command.name} needs an angle in degrees, e.g. '${command.name} 90'`, 'BAD_COMMAND');
    }
    return { command, arg };
  }
  if (rest.length > (command.arg ? 1 : 0)) throw new NxtLinkError(`${command.name} takes no argument, got '${rest.join(' ')}'`, 'BAD_COMMAND');
  return { command, arg: rest[0] };
}

module.exports = { NXTLOGO, parseCommandLine };
