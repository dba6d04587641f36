'use strict';
// The evolver's public interface (docs/evolver.md). Shared by Node, the renderer and workers:
// no Node built-ins here; Node's worker_threads glue is pool-node.js.
const { parseGrammar, analyseGrammarText, grammarFromObject, grammarToBnf } = require('./grammar');
const { toolboxGrammar, toolboxGrammarObject } = require('./toolbox-grammar');
const { mapGenome, bitsToCodons } = require('./mapper');
const { reverseMap } = require('./reverse');
const { resolveSettings } = require('./settings');
const { createFitness, resolveFitnessSpec } = require('./fitness');
const { createPool } = require('./pool');
const { runSearch } = require('./ga');
const { evolve } = require('./evolve');
const { explore } = require('./explore');
const { GrammarError, SettingsError } = require('./errors');

module.exports = {
  parseGrammar, analyseGrammarText, grammarFromObject, grammarToBnf, toolboxGrammar, toolboxGrammarObject,
  mapGenome, bitsToCodons, reverseMap,
  resolveSettings, createFitness, resolveFitnessSpec, createPool, runSearch, evolve, explore,
  GrammarError, SettingsError,
};
