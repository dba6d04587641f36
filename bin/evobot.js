#!/usr/bin/env node
'use strict';
// The `evobot` command line: a thin entry that hands over to cli/main.js.
require('../cli/main').main(process.argv.slice(2)).then(
  (code) => { process.exitCode = code; },
  (err) => { process.stderr.write(`evobot: internal error: ${err && err.stack || err}\n`); process.exitCode = 1; },
);
