'use strict';
// "Use the blocks in my toolbox": a GE grammar that derives only programs made of the blocks
// the child can see at their toolbox level. Built from the toolbox JSON (blocks/toolbox.js),
// so a block added to or removed from a level changes the grammar with it.
const { toolbox, wordForBlockType } = require('../../../blocks');
const { primitive } = require('../../../lang/primitives');
const { grammarFromObject, grammarToBnf } = require('../../../evolver');

// Sensible numeric choices for each kind of block input (the thesis's grammars use a handful).
const CHOICES = {
  angle: [15, 30, 45, 60, 75, 90, 105, 120, 135, 150, 165, 180],
  count: [2, 3, 4, 5, 10],
  ms: [100, 250, 500],
  cm: [5, 10, 20, 40, 80],
  colour: ['black', 'white', 'red', 'orange', 'yellow', 'green', 'cyan', 'blue', 'magenta', 'grey'],
};
const ARG_RULE = { degrees: 'angle', ms: 'ms', colour: 'colour' };

/** Every block the toolbox of `level` offers, with the shadow blocks its entries carry. */
function offeredBlockTypes(level) {
  const blocks = new Map(); // type → has an input (e.g. left vs. left-by)
  const shadows = new Set();
  const walk = (item) => {
    if (item.kind === 'block') {
      const inputs = Object.values(item.inputs || {});
      blocks.set(item.type, inputs.length > 0);
      for (const input of inputs) if (input.shadow) shadows.add(input.shadow.type);
    }
    (item.contents || []).forEach(walk);
  };
  walk(toolbox({ level }));
  return { blocks, shadows };
}

/** The action and test alternatives the offered primitive blocks give. */
function primitiveAlternatives(blocks) {
  const actions = [];
  const tests = [];
  for (const [type, hasInput] of blocks) {
    const word = wordForBlockType(type);
    const entry = typeof word === 'string' && primitive(word);
    if (!entry) continue;
    const text = hasInput ? `${word} <${ARG_RULE[entry.arg.kind]}>` : word;
    if (entry.action) actions.push(text);
    else if (entry.returns === 'boolean') tests.push(text);
  }
  return { actions, tests };
}

/**
 * The grammar object (for grammarFromObject) of a toolbox level.
 * @param {'beginner'|'expert'} level
 * @returns {{start: string, rules: Object<string, string[]>}}
 */
function toolboxGrammarObject(level) {
  const { blocks } = offeredBlockTypes(level);
  const has = (type) => blocks.has(type);
  const { actions, tests } = primitiveAlternatives(blocks);
  if (actions.length === 0) throw new Error(`the ${level} toolbox has no action blocks to build programs from`);
  if (has('evobot_distance') && has('evobot_compare')) tests.push('( distance < <cm> )', '( distance > <cm> )');

  // Actions three times as likely as control blocks, so random programs stay short.
  const statement = [...Array(3).fill('<action>')];
  const conditions = tests.length > 0;
  if (conditions && has('evobot_if')) statement.push('if <condition> [ <statements> ]');
  if (conditions && has('evobot_ifelse')) statement.push('ifelse <condition> [ <statements> ] [ <statements> ]');
  if (conditions && has('evobot_while')) statement.push('while <condition> [ <statements> ]');
  if (has('evobot_repeat')) statement.push('repeat <count> [ <statements> ]');
  if (has('evobot_forever')) statement.push('forever [ <statements> ]');

  const rules = {
    program: ['<statements>'],
    statements: ['<statement>', '<statement> <statements>'],
    statement,
    action: actions,
  };
  if (statement.some((s) => s.includes('<condition>'))) {
    const condition = ['<test>'];
    if (has('evobot_not')) condition.push('not <test>');
    if (has('evobot_logic')) condition.push('( <test> and <test> )', '( <test> or <test> )');
    rules.condition = condition;
    rules.test = tests;
  }
  // Only the numeric rules some alternative names, so the grammar has no unreachable rules.
  const used = JSON.stringify(rules);
  for (const [name, values] of Object.entries(CHOICES)) {
    if (used.includes(`<${name}>`)) rules[name] = values.map(String);
  }
  return { start: 'program', rules };
}

/** The toolbox grammar of a level, parsed, and as BNF text for the teacher's view. */
function toolboxGrammar(level) {
  const object = toolboxGrammarObject(level);
  const grammar = grammarFromObject(object, { source: `${level} toolbox` });
  return { object, grammar, text: grammarToBnf(grammar) };
}

module.exports = { toolboxGrammar, toolboxGrammarObject, offeredBlockTypes, CHOICES };
