'use strict';
// `evobot bench [--json] [--only part,part]`: runs every benchmark part in bench/parts/ on this thread.
const { parseOptions } = require('../args');
const { runBenchmarks } = require('../../bench');

const summary = 'speed benchmarks (episodes/s, evaluations/s, thesis ratios)';

const synopsis = 'evobot bench [--only part,part] [--quick] [--json]';
const OPTIONS = {
  json: { type: 'boolean', default: false, help: 'print one JSON document on stdout' },
  only: { type: 'string', arg: 'part,part', help: 'run only these parts (bench/parts/<key>.js)' },
  quick: { type: 'boolean', default: false, help: 'shorter runs, rougher figures' },
};

async function run(argv, io) {
  const options = parseOptions(argv, OPTIONS);
  const only = options.only ? options.only.split(',') : null;
  const report = await runBenchmarks({
    only,
    quick: options.quick,
    log: options.json ? () => {} : (line) => io.stdout(line + '\n'),
  });
  if (options.json) io.stdout(JSON.stringify(report) + '\n');
  return 0;
}

module.exports = { summary, synopsis, options: OPTIONS, run };
