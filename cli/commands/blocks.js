'use strict';
// `evobot blocks --program <file|-> [--json] [--nxc [--steps N]]`: the Blockly workspace JSON
// a behaviour program becomes (what the editor loads), or with --nxc the program as NXC
// for the NXT brick.
const { parseOptions, UsageError } = require('../args');
const { parse } = require('../../lang');
const { astToWorkspace } = require('../../blocks/convert');
const { generateNxc } = require('../../nxc/generate');
const { stringifyDeep } = require('../../blocks/deep-json');
const { readInput } = require('../../blocks/read-input-node');
const { MAX_STEPS } = require('../../sim/limits');

const summary = 'a behaviour program as Blockly workspace JSON (or --nxc: NXC for the NXT)';

const synopsis = 'evobot blocks --program <file|-> [--json] [--nxc [--steps N]]';
const OPTIONS = {
  program: { type: 'string', arg: 'file|-', help: 'the behaviour program ('-': read it from stdin)' },
  json: { type: 'boolean', default: false, help: 'the workspace JSON on one line' },
  nxc: { type: 'boolean', default: false, help: 'print NXC source for the NXT instead' },
  steps: { type: 'integer', min: 1, max: MAX_STEPS, help: 'with --nxc: how many steps the NXT program runs' },
};

async function run(argv, io) {
  const options = parseOptions(argv, OPTIONS);
  if (!options.program) throw new UsageError('--program <file|-> is required');
  if (options.steps !== undefined && !options.nxc) throw new UsageError('--steps only applies with --nxc');
  if (options.nxc && options.json) throw new UsageError('--nxc prints NXC source; it cannot be combined with --json');

  const { text, name } = await readInput(options.program, io, 'program');
  const ast = parse(text, { source: name });
  if (options.nxc) {
    io.stdout(generateNxc(ast, undefined, options.steps ? { steps: options.steps } : {}));
    return 0;
  }
  const workspace = astToWorkspace(ast);
  io.stdout(stringifyDeep(workspace, options.json ? 0 : 2) + '\n');
  return 0;
}

module.exports = { summary, synopsis, options: OPTIONS, run };
