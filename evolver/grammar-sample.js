'use strict';
// Does a grammar derive behaviour programs? A grammar can be well-formed BNF and still derive
// only text the behaviour language rejects (`<s> ::= frob`); evolution would then find nothing.
// This derives a sample of phenotypes the way sensible initialisation does, parses each, and
// points the words the language does not know back at the productions that contain them.
const lang = require('../lang');
const { initialGenomes } = require('./init');
const { mapGenome } = require('./mapper');
const { createRandom } = require('./random');
const { resolveSettings } = require('./settings');

const UNKNOWN_WORD = /^unknown word '([^']+)'/;

const escapeRegExp = (s) => s.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');

/** The productions whose terminal text contains `word` (as a whole word, any case): [{rule, line, col}]. */
function productionsWithWord(grammar, word) {
  const pattern = new RegExp(`(^|[^A-Za-z0-9_:?-])${escapeRegExp(word)}($|[^A-Za-z0-9_:?-])`, 'i');
  const found = [];
  grammar.rules.forEach((rule) => rule.alts.forEach((alt, a) => {
    if (alt.some((s) => s < 0 && pattern.test(grammar.terminals[~s]))) {
      const loc = (rule.altLocs && rule.altLocs[a]) || rule;
      found.push({ rule: rule.name, line: loc.line, col: loc.col });
    }
  }));
  return found;
}

/**
 * @param {import('./grammar').Grammar} grammar a grammar without errors
 * @returns {{samples, distinct, parsed, unmapped, unknownWords: {word, rule, line, col}[], example: {phenotype, problem}|null}}
 *   `parsed` counts distinct phenotypes the language accepts; `example` is one it rejects.
 */
function sampleGrammar(grammar, { samples = 200, seed = 1 } = {}) {
  const settings = { ...resolveSettings({}), initialisation: 'sensible' };
  const map = (genome) => mapGenome(grammar, genome, settings).phenotype;
  const genomes = initialGenomes(grammar, createRandom(seed), settings, samples, map);
  const phenotypes = genomes.map(map);
  const distinct = [...new Set(phenotypes.filter((p) => p !== null))];
  const words = new Set();
  let parsed = 0;
  let example = null;
  for (const phenotype of distinct) {
    try {
      lang.parse(phenotype);
      parsed += 1;
    } catch (err) {
      if (!err.userFacing) throw err;
      const unknown = UNKNOWN_WORD.exec(err.detail || '');
      if (unknown) words.add(unknown[1]);
      if (!example) example = { phenotype, problem: err.message };
    }
  }
  const unknownWords = [...words].sort().flatMap((word) => productionsWithWord(grammar, word).map((p) => ({ word, ...p })));
  const unmapped = phenotypes.filter((p) => p === null).length;
  return { samples, distinct: distinct.length, parsed, unmapped, unknownWords, example };
}

/** The sample's findings as `grammar check` problems: a warning per unknown word, an error if nothing parsed. */
function sampleProblems(grammar, sample) {
  const problems = sample.unknownWords.map((u) => ({
    severity: 'warning', line: u.line, col: u.col,
    message: `'${u.word}' is not a word of the behaviour language (in a production of <${u.rule}>)`,
  }));
  if (sample.parsed === 0) {
    const why = sample.example ? `; e.g. '${sample.example.phenotype.slice(0, 60)}': ${sample.example.problem}` : ' (none could be mapped)';
    problems.unshift({
      severity: 'error', line: grammar.rules[0].line, col: grammar.rules[0].col,
      message: `none of ${sample.samples} sampled derivations is a valid behaviour program${why}`,
    });
  }
  return problems;
}

module.exports = { sampleGrammar, sampleProblems };
