'use strict';
// `evobot bench [--json] [--only part,part]`: runs every benchmark part in bench/parts/ on this thread.
const { parseArgs } = require('../args');
const { runBenchmarks } = require('../../bench');

const summary = 'speed benchmarks (episodes/s, evaluations/s, thesis ratios)';

async function run(argv, io) {
  const { options } = parseArgs(argv, {
    json: { type: 'boolean', default: false },
    only: { type: 'string' },
    quick: { type: 'boolean', default: false },
  });
  const only = options.only ? options.only.split(',') : null;
  const report = await runBenchmarks({
    only,
    quick: options.quick,
    log: options.json ? () => {} : (line) => io.stdout(line + '\n'),
  });
  if (options.json) io.stdout(JSON.stringify(report) + '\n');
  return 0;
}

module.exports = { summary, run };
