'use strict';
// `evobot arenas [--json]`: the built-in arenas, [{name, title, width, height, kind}].
const { parseOptions } = require('../args');
const { listArenas } = require('../../sim/arenas');

const summary = 'list the built-in arenas';
const synopsis = 'evobot arenas [--json]';
const OPTIONS = { json: { type: 'boolean', default: false, help: 'print one JSON document on stdout' } };

async function run(argv, io) {
  const options = parseOptions(argv, OPTIONS);
  const arenas = listArenas();
  if (options.json) {
    io.stdout(JSON.stringify(arenas) + '\n');
    return 0;
  }
  const rows = arenas.map((a) => {
    const unit = a.kind === 'grid' ? 'cells' : 'cm';
    return `${a.name.padEnd(14)} ${a.title.padEnd(24)} ${`${a.width}×${a.height} ${unit}`.padEnd(16)} ${a.kind}`;
  });
  io.stdout(rows.join('\n') + '\n');
  return 0;
}

module.exports = { summary, synopsis, options: OPTIONS, run };
