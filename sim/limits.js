'use strict';
// The simulator's bounds on what it is given, in one place so the CLI, the app, the arena
// validator and the fuzz script refuse the same values. Each keeps an input from exhausting
// memory or time; each is far beyond what a real arena or run needs.

// An episode's per-step buffers take ~14 bytes a step: a million steps is 14 MB.
const MAX_STEPS = 1000000;

module.exports = { MAX_STEPS };
