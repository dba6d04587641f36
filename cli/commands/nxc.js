'use strict';
// `evobot nxc --program <file|-> [--out F.nxc] [--steps N] [--goal colour|marker|none]`: the program as
// NXC source for the NXT (nxc/generate.js), on stdout or into a file.
const fs = require('fs');
const { parseOptions, UsageError } = require('../args');
const { programArg } = require('../inputs');
const lang = require('../../lang');
const { generateNxc, GOALS } = require('../../nxc/generate');
const { MAX_STEPS } = require('../../sim/limits');

const summary = 'a behaviour program as NXC source for the NXT brick';
const synopsis = 'evobot nxc --program <file|-> [--out F.nxc] [--steps N] [--goal colour|marker|none]';
const OPTIONS = {
  program: { type: 'string', arg: 'file|-', help: "the behaviour program ('-': read it from stdin)" },
  out: { type: 'string', arg: 'F.nxc', help: 'write the NXC to this file instead of stdout' },
  steps: { type: 'integer', default: 300, min: 1, max: MAX_STEPS, help: 'how many steps the program runs on the brick' },
  goal: { type: 'string', default: 'colour', choices: GOALS, help: "how the goal is sensed: the colour sensor on yellow, the emulator's S2 goal marker, or never" },
};

/** Parses --program, --steps and --goal and generates the NXC (shared with `evobot compile`). */
async function nxcFromOptions(options, io) {
  if (!options.program) throw new UsageError('--program <file|-> is required');
  const source = await programArg(options.program, io);
  const program = lang.parse(source.text, { source: source.name });
  return { nxc: generateNxc(program, undefined, { steps: options.steps, goal: options.goal }), source };
}

async function run(argv, io) {
  const options = parseOptions(argv, OPTIONS);
  const { nxc } = await nxcFromOptions(options, io);
  if (options.out) fs.writeFileSync(options.out, nxc);
  else io.stdout(nxc);
  return 0;
}

module.exports = { summary, synopsis, options: OPTIONS, run, nxcFromOptions };
