'use strict';
// Runs the benchmark parts (bench/parts/*.js). A part exports
// { key, title, run({quick, log}) -> Promise<result object> }; the report maps key -> result,
// the shape fixed by the CLI contract (`evobot bench --json`).
const fs = require('fs');
const path = require('path');

const PARTS_DIR = path.join(__dirname, 'parts');

function loadParts() {
  return fs.readdirSync(PARTS_DIR)
    .filter((f) => f.endsWith('.js'))
    .sort()
    .map((f) => require(path.join(PARTS_DIR, f)));
}

async function runBenchmarks({ only = null, quick = false, log = () => {} } = {}) {
  const report = {};
  for (const part of loadParts()) {
    if (only && !only.includes(part.key)) continue;
    log(`== ${part.title}`);
    report[part.key] = await part.run({ quick, log });
  }
  return report;
}

module.exports = { runBenchmarks, loadParts };
