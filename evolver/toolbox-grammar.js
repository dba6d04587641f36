'use strict';
// The grammar of "use the blocks in my toolbox": given what a toolbox offers, in the language's
// own words, a GE grammar that derives only programs made of those words. Argument kinds come
// from the primitives table, so a new primitive needs no change here. The app turns its toolbox
// blocks into these words (blocks/level-grammar.js); this module knows no blocks.
const { primitive } = require('../lang/primitives');
const { grammarFromObject } = require('./grammar');
const { GrammarError } = require('./errors');

const CONTROL = {
  if: 'if <condition> [ <statements> ]',
  ifelse: 'ifelse <condition> [ <statements> ] [ <statements> ]',
  while: 'while <condition> [ <statements> ]',
  repeat: 'repeat <count> [ <statements> ]',
  forever: 'forever [ <statements> ]',
};
const CONTROL_WORDS = Object.freeze(Object.keys(CONTROL));

// A handful of sensible values per rule, as the thesis's grammars have (angles every 15°).
const VALUE_CHOICES = Object.freeze({
  angle: ['15', '30', '45', '60', '75', '90', '105', '120', '135', '150', '165', '180'],
  count: ['2', '3', '4', '5', '10'],
  ms: ['100', '250', '500'],
  cm: ['5', '10', '20', '40', '80'],
  colour: ['black', 'white', 'red', 'orange', 'yellow', 'green', 'cyan', 'blue', 'magenta', 'grey'],
});
const VALUE_RULE = { degrees: 'angle', ms: 'ms', colour: 'colour' }; // argument kind → value rule

// Actions are this many times as likely as each control statement, so random programs stay short.
const ACTION_WEIGHT = 3;

const OPTIONS = ['primitives', 'control', 'comparisons', 'not', 'andOr', 'values'];

/**
 * The grammar object (for grammarFromObject) of what a toolbox offers.
 * @param {Object} offered
 * @param {Array<string|{name: string, argument: boolean}>} offered.primitives canonical names of
 *   actions and reporters; a name alone offers every form the language has (`left` and
 *   `left <angle>`), `{name, argument}` only the form with or without its argument
 * @param {string[]} [offered.control] any of if, ifelse, while, repeat, forever
 * @param {boolean} [offered.comparisons] `( distance < <cm> )` and `>` when `distance` is offered
 * @param {boolean} [offered.not] `not <test>`
 * @param {boolean} [offered.andOr] `( <test> and <test> )` and `or`
 * @param {Object<string, Array<string|number>>} [offered.values] replaces VALUE_CHOICES tables
 * @returns {{start: string, rules: Object<string, string[]>}}
 */
function toolboxGrammarObject(offered) {
  const unknownOption = Object.keys(offered).find((key) => !OPTIONS.includes(key));
  if (unknownOption) fail(`unknown option '${unknownOption}' (expected ${OPTIONS.join(', ')})`);
  const { primitives = [], control = ['ifelse'], comparisons = false, not = false, andOr = false, values = {} } = offered;
  const choices = valueChoices(values);
  const unknownControl = control.find((word) => !CONTROL[word]);
  if (unknownControl) fail(`unknown control statement '${unknownControl}' (expected ${CONTROL_WORDS.join(', ')})`);

  const actions = [];
  const tests = [];
  const names = new Set();
  for (const item of primitives) {
    const { entry, forms } = primitiveForms(item);
    if (entry.evolve === false) continue; // terminate, error?: the primitives table says why
    if (entry.action) actions.push(...forms);
    else if (entry.returns === 'boolean') tests.push(...forms);
    names.add(entry.name);
  }
  if (actions.length === 0) fail('needs at least one action block to build programs from');
  // distance is the one number sensor; it is only useful compared with a distance.
  if (comparisons && names.has('distance')) tests.push('( distance < <cm> )', '( distance > <cm> )');

  // A condition needs a sensing block: without one, only repeat and forever of the control apply.
  const statements = CONTROL_WORDS
    .filter((word) => control.includes(word) && (tests.length > 0 || !CONTROL[word].includes('<condition>')))
    .map((word) => CONTROL[word]);
  const rules = {
    program: ['<statements>'],
    statements: ['<statement>', '<statement> <statements>'],
    statement: statements.length ? [...Array(ACTION_WEIGHT).fill('<action>'), ...statements] : ['<action>'],
    action: unique(actions),
  };
  if (statements.some((s) => s.includes('<condition>'))) {
    rules.condition = ['<test>'];
    if (not) rules.condition.push('not <test>');
    if (andOr) rules.condition.push('( <test> and <test> )', '( <test> or <test> )');
    rules.test = unique(tests);
  }
  // Only the value rules some alternative names, so every rule of the grammar is reachable.
  const named = referencedRules(rules);
  for (const [name, list] of Object.entries(choices)) if (named.has(name)) rules[name] = list;
  return { start: 'program', rules };
}

/** The parsed toolbox grammar (see toolboxGrammarObject). */
function toolboxGrammar(offered, { source = 'toolbox grammar' } = {}) {
  return grammarFromObject(toolboxGrammarObject(offered), { source });
}

function fail(message) {
  throw new GrammarError(`toolbox: ${message}`);
}

function valueChoices(values) {
  const out = { ...VALUE_CHOICES };
  for (const [name, list] of Object.entries(values)) {
    if (!VALUE_CHOICES[name]) fail(`values.${name}: no such value rule (expected ${Object.keys(VALUE_CHOICES).join(', ')})`);
    if (!Array.isArray(list) || list.length === 0 || !list.every((v) => typeof v === 'number' || (typeof v === 'string' && /^\S+$/.test(v)))) {
      fail(`values.${name}: expected a non-empty list of numbers or single words`);
    }
    out[name] = list.map(String);
  }
  return out;
}

/** A primitive's entry and the alternatives it offers (`left`, `left <angle>`). */
function primitiveForms(item) {
  const { name, argument } = typeof item === 'string' ? { name: item } : item;
  const entry = primitive(name);
  if (!entry) fail(`'${name}' is not a primitive of the behaviour language`);
  if (entry.name !== name) fail(`'${name}' is another spelling of '${entry.name}': name the primitive '${entry.name}'`);
  if (argument !== undefined && typeof argument !== 'boolean') fail(`'${name}': argument must be true or false`);
  if (!entry.arg) {
    if (argument) fail(`'${name}' takes no argument`);
    return { entry, forms: [name] };
  }
  if (argument === false && !entry.arg.optional) fail(`'${name}' needs its argument (${entry.arg.kind})`);
  const bare = name;
  const withArg = `${name} <${VALUE_RULE[entry.arg.kind]}>`;
  if (argument === undefined) return { entry, forms: entry.arg.optional ? [bare, withArg] : [withArg] };
  return { entry, forms: [argument ? withArg : bare] };
}

function unique(list) {
  return [...new Set(list)];
}

function referencedRules(rules) {
  const named = new Set();
  for (const alternative of Object.values(rules).flat()) {
    for (const [, name] of alternative.matchAll(/<([a-z]+)>/g)) named.add(name);
  }
  return named;
}

module.exports = { toolboxGrammar, toolboxGrammarObject, CONTROL_WORDS, VALUE_CHOICES };
