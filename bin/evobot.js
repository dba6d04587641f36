#!/usr/bin/env node
'use strict';
// The `evobot` command line: a thin entry that hands over to the command's bundle when it has
// one (cli/command-bundles.js: one file with its code cached starts faster), else to cli/main.js.
const { bundledCommand, BUNDLED } = require('../cli/command-bundles');

// A one-shot command is a short job: V8's optimising compiler, inlining up to 920 bytes of
// bytecode into each function it optimises, spends more CPU compiling than the inlined code
// gives back in a run of a second or two (half of Table 5.2 row 1's CPU went to compiling). At
// 300, row 1 takes about an eighth less CPU and longer jobs the same (docs/evolver.md, "Speed").
// Set before any code is optimised; the code caches are made and read under the same flags.
const SHORT_JOB_FLAGS = '--max-inlined-bytecode-size-cumulative=300';

async function start(argv) {
  const bundled = await bundledCommand(argv[0]);
  return bundled ? bundled(argv.slice(1)) : require('../cli/main').main(argv);
}

/**
 * Ends a one-shot command's process once its output is written. Left to end by itself, Node first
 * waits for V8's background work still queued (optimising functions the run made hot at its end,
 * which no code will call again): tens of milliseconds of a small job. Should a stream never
 * answer, the process still ends by itself with the same code.
 */
function exitWhenWritten(code) {
  process.exitCode = code;
  let open = 2;
  const written = () => {
    open -= 1;
    if (open === 0) process.exit(code);
  };
  process.stdout.write('', written);
  process.stderr.write('', written);
}

const argv = process.argv.slice(2);
if (BUNDLED.has(argv[0])) require('v8').setFlagsFromString(SHORT_JOB_FLAGS);
start(argv).then(
  // Long-running commands (the NXT emulator and its links) end when their own handles close.
  (code) => { if (BUNDLED.has(argv[0])) exitWhenWritten(code); else process.exitCode = code; },
  (err) => { process.stderr.write(`evobot: internal error: ${err && err.stack || err}\n`); process.exitCode = 1; },
);
