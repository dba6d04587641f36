'use strict';
// A grammar built from the blocks a child has in the toolbox: the chosen primitives (names from
// lang/primitives.js) and control statements, so evolution only writes programs made of those
// blocks. Argument kinds come from the primitives table, so a new primitive needs no change here.
const { primitiveNamed } = require('../lang/primitives');
const { grammarFromObject } = require('./grammar');
const { GrammarError } = require('./errors');

const CONTROL = {
  if: 'if <condition> [ <statements> ]',
  ifelse: 'ifelse <condition> [ <statements> ] [ <statements> ]',
  repeat: 'repeat <count> [ <statements> ]',
  while: 'while <condition> [ <statements> ]',
};

const DEFAULT_VALUES = {
  degrees: ['15', '30', '45', '60', '90', '120', '180'],
  ms: ['100', '250', '500'],
  colour: ['white', 'black', 'red', 'yellow', 'green', 'blue', 'grey'],
  count: ['2', '3', '4', '5'],
};

/**
 * @param {{primitives: string[], control?: string[], values?: {degrees?, ms?, colour?, count?}}} toolbox
 *   primitives: canonical names (actions and reporters); control: any of if, ifelse, repeat, while
 * @returns {import('./grammar').Grammar}
 */
function toolboxGrammar({ primitives, control = ['ifelse'], values = {} }) {
  const vals = { ...DEFAULT_VALUES, ...values };
  const entries = primitives.map((name) => {
    try {
      return primitiveNamed(name);
    } catch (err) {
      throw new GrammarError(`toolbox: '${name}' is not a primitive of the behaviour language`);
    }
  });
  const unknown = control.filter((c) => !CONTROL[c]);
  if (unknown.length) throw new GrammarError(`toolbox: unknown control statement '${unknown[0]}' (expected ${Object.keys(CONTROL).join(', ')})`);
  const actions = entries.filter((e) => e.action);
  const reporters = entries.filter((e) => !e.action && e.returns === 'boolean');
  if (actions.length === 0) throw new GrammarError('toolbox: needs at least one action block to build programs from');
  // A condition needs a sensing block: without one, only `repeat` of the control blocks applies.
  const statement = ['<action>', ...control.filter((c) => c === 'repeat' || reporters.length > 0).map((c) => CONTROL[c])];
  const rules = {
    program: ['<statements>'],
    statements: ['<statement>', '<statement> <statements>'],
    statement,
    action: actions.flatMap((e) => withArgument(e)),
  };
  if (reporters.length) rules.condition = reporters.flatMap((e) => withArgument(e));
  const kinds = new Set(entries.filter((e) => e.arg).map((e) => e.arg.kind));
  if (control.includes('repeat')) kinds.add('count');
  for (const kind of kinds) rules[kind] = vals[kind];
  return grammarFromObject({ start: 'program', rules }, { source: 'toolbox grammar' });
}

/** One primitive's alternatives: bare when its argument is optional, and with `<kind>` when it has one. */
function withArgument(entry) {
  if (!entry.arg) return [entry.name];
  const withArg = `${entry.name} <${entry.arg.kind}>`;
  return entry.arg.optional ? [entry.name, withArg] : [withArg];
}

module.exports = { toolboxGrammar };
