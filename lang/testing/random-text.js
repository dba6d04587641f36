'use strict';
// Random program *texts* for property tests and the fuzz script: what people and grammars write,
// spellings included (any case, `_` and dashes for `-`, ROBOT:: prefixes, words glued together,
// letters from other scripts, odd numbers), mostly well formed, sometimes not. The printer
// round trip is checked on every text the parser accepts (tests/lang/round-trip.test.js).
// Deterministic for a given random source.
const { PRIMITIVES } = require('../primitives');
const { COLOUR_NAMES } = require('../colours');

// Letters that case-map oddly (İ lower-cases to i + a combining dot; ß, ǅ, Σ/ς), other scripts,
// a combining mark, and the dashes and underscore that read as '-'.
const LETTERS = ['a', 'b', 'x', 'Q', 'é', 'İ', 'ß', 'ǅ', 'Σ', 'ς', 'ж', 'ü', 'ﬁ', '字', 'i\u0307', 'ǈ'];
const JOINERS = ['', '-', '_', '–', '—', '?', '.', '1', '0'];
const NUMBERS = ['0', '5', '05', '90', '-3', '.5', '9.9', '1e3', '1e-7', '2E+2', '-0', '1e308', '123456789012345678901234', '0.1', '7.', '1e999', '-0.0'];
const OPERATORS = ['+', '-', '*', '/', '<', '>', '=', '<=', '>=', '!=', '<>', 'and', 'or', 'AND'];

function spell(word, random) {
  const cased = random() < 0.3 ? word.toUpperCase() : random() < 0.2 ? word[0].toUpperCase() + word.slice(1) : word;
  const dashed = cased.replace(/-/g, () => ['-', '_', '–', '—'][Math.floor(random() * 4)]);
  return random() < 0.2 ? `ROBOT::${dashed}` : dashed;
}

function createTextGenerator(random) {
  const int = (n) => Math.floor(random() * n);
  const pick = (list) => list[int(list.length)];
  const actions = PRIMITIVES.filter((p) => p.action);
  const reporters = PRIMITIVES.filter((p) => !p.action);
  const names = [];

  function name() {
    if (names.length && random() < 0.6) return pick(names);
    let text = random() < 0.15 ? pick(['_', '—', '–', '-']) : '';
    const length = 1 + int(4);
    for (let i = 0; i < length; i++) text += (i ? pick(JOINERS) : '') + pick(LETTERS);
    names.push(text);
    return text;
  }

  function value(depth) {
    const r = random();
    if (depth <= 0 || r < 0.35) {
      const atom = int(6);
      if (atom === 0) return pick(NUMBERS);
      if (atom === 1) return `:${name()}`;
      if (atom === 2) return spell(pick(COLOUR_NAMES), random);
      if (atom === 3) return pick(['true', 'FALSE']);
      const reporter = pick(reporters);
      return reporter.arg ? `${spell(reporter.name, random)} ${value(0)}` : spell(reporter.name, random);
    }
    if (r < 0.5) return `(${value(depth - 1)})`;
    if (r < 0.6) return `not ${value(depth - 1)}`;
    if (r < 0.65) return `random ${value(0)}`;
    if (r < 0.7) return `- ${value(0)}`;
    return `${value(depth - 1)} ${pick(OPERATORS)} ${value(depth - 1)}`;
  }

  function block(depth) {
    return `[ ${statements(depth - 1, 1 + int(3)).join(' ')} ]`;
  }

  function statement(depth) {
    const r = random();
    if (depth <= 0 || r < 0.45) {
      const action = pick(actions);
      const arg = action.arg && random() < 0.6 ? ` ${value(1)}` : '';
      return spell(action.name, random) + arg;
    }
    if (r < 0.55) return `set ${name()} ${value(2)}`;
    if (r < 0.65) return `if ${value(2)} ${block(depth)}`;
    if (r < 0.75) return `ifelse ${value(2)} ${block(depth)} ${block(depth)}`;
    if (r < 0.82) return `repeat ${value(1)} ${block(depth)}`;
    if (r < 0.88) return `while ${value(1)} ${block(depth)}`;
    if (r < 0.92) return `forever ${block(depth)}`;
    return spell(pick(actions).name, random) + spell(pick(actions).name, random); // glued, as grammars do
  }

  function statements(depth, count) {
    return Array.from({ length: count }, () => statement(depth));
  }

  /** One program text; `noise` in [0, 1] is the chance of a random edit (a character inserted, removed or swapped). */
  return function program({ noise = 0.2 } = {}) {
    names.length = 0;
    const parts = [];
    const procedures = int(3);
    for (let p = 0; p < procedures; p++) {
      const params = Array.from({ length: int(3) }, () => `:${name()}`);
      parts.push(`to ${name()} ${params.join(' ')}\n  ${statements(2, 1 + int(3)).join('\n  ')}\nend`);
    }
    parts.push(...statements(3, 1 + int(5)));
    let text = parts.join(random() < 0.5 ? '\n' : ' ');
    while (random() < noise) {
      const at = int(text.length + 1);
      const edit = int(3);
      if (edit === 0) text = text.slice(0, at) + pick(['[', ']', '(', ')', ':', ';', '-', '\n', '0', 'é', '\u0301', ' ']) + text.slice(at);
      else if (edit === 1) text = text.slice(0, at) + text.slice(at + 1);
      else text = text.slice(0, at) + text.slice(at + 1, at + 2) + text.slice(at, at + 1) + text.slice(at + 2);
    }
    return text;
  };
}

module.exports = { createTextGenerator };
