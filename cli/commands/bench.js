'use strict';
// `evobot bench [--json] [--only part,part]`: runs every benchmark part in bench/parts/ on this thread.
const { parseOptions, UsageError } = require('../args');
const { runBenchmarks, loadParts } = require('../../bench');

const summary = 'speed benchmarks (episodes/s, evaluations/s, thesis ratios)';

const synopsis = 'evobot bench [--only part,part] [--quick] [--json]';
const OPTIONS = {
  json: { type: 'boolean', default: false, help: 'print one JSON document on stdout' },
  only: { type: 'string', arg: 'part,part', help: "run only these parts, by their keys (an unknown key is refused, naming the parts' keys)" },
  quick: { type: 'boolean', default: false, help: 'shorter runs, rougher figures' },
};

async function run(argv, io) {
  const options = parseOptions(argv, OPTIONS);
  const only = options.only ? options.only.split(',') : null;
  // A mistyped key would otherwise run nothing and exit 0, as if the figures were there.
  const keys = only ? loadParts().map((part) => part.key) : [];
  const unknown = only ? only.filter((key) => !keys.includes(key)) : [];
  if (unknown.length) throw new UsageError(`--only: no bench part '${unknown[0]}' (parts: ${keys.join(', ')})`);
  const report = await runBenchmarks({
    only,
    quick: options.quick,
    log: options.json ? () => {} : (line) => io.stdout(line + '\n'),
  });
  if (options.json) io.stdout(JSON.stringify(report) + '\n');
  return 0;
}

module.exports = { summary, synopsis, options: OPTIONS, run };
