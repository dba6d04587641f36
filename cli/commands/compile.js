'use strict';
// `evobot compile --program <file|-> --out F.rxe [--steps N] [--goal …] [--nxc F.nxc] [--json]`: the program
// as an executable for the stock NXT firmware, compiled by the real nbc (nxc/compile-node.js).
const fs = require('fs');
const { parseOptions, UsageError } = require('../args');
const { compileNxc } = require('../../nxc/compile-node');
const nxcCommand = require('./nxc');

const summary = 'compile a behaviour program to an .rxe for the NXT (needs nbc)';
const synopsis = 'evobot compile --program <file|-> --out F.rxe [--steps N] [--goal colour|marker|none] [--nxc F.nxc] [--json]';
const OPTIONS = {
  ...nxcCommand.options,
  out: { type: 'string', arg: 'F.rxe', help: 'the executable to write' },
  nxc: { type: 'string', arg: 'F.nxc', help: 'also keep the NXC source nbc compiled' },
  json: { type: 'boolean', default: false, help: 'print {out, bytes} as JSON' },
};

async function run(argv, io) {
  const options = parseOptions(argv, OPTIONS);
  if (!options.out) throw new UsageError('--out F.rxe is required');
  const { nxc } = await nxcCommand.nxcFromOptions(options, io);
  if (options.nxc) fs.writeFileSync(options.nxc, nxc);
  const rxe = compileNxc(nxc, { nbc: process.env.EVOBOT_NBC || 'nbc' }); // EVOBOT_NBC: another nbc (docs/nxc.md)
  fs.writeFileSync(options.out, rxe);
  io.stdout(options.json ? `${JSON.stringify({ out: options.out, bytes: rxe.length })}\n` : `${options.out}: ${rxe.length} bytes for NXT firmware 1.28+\n`);
  return 0;
}

module.exports = { summary, synopsis, options: OPTIONS, run };
