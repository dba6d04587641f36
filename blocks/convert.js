'use strict';
// AST ⇄ Blockly workspace JSON, both ways, as plain JSON (no Blockly import), so the CLI,
// the evolver's gallery and tests can use it in Node. The AST is the source of truth
// (docs/language.md); every AST the language can say becomes blocks that convert back to
// the same AST, and every block's id travels as the AST node's `id`.
const { ARITHMETIC_OPS, COMPARE_OPS, LOGIC_OPS, primitiveBlock, blockForWord, wordForBlockType } = require('./words');
const { shadowFor } = require('./shadows');
const { arrangeColumn, keepPlacement } = require('./layout');
const { COLOUR_NAMES } = require('../lang/colours');
const { builtIn } = require('../lang/vocabulary');
const { checkWorkspaceShape } = require('./workspace-shape');

const COLOURS = new Set(COLOUR_NAMES);
const BINARY_BLOCK = new Map([
  ...ARITHMETIC_OPS.map((op) => [op, 'evobot_arithmetic']),
  ...COMPARE_OPS.map((op) => [op, 'evobot_compare']),
  ...LOGIC_OPS.map((op) => [op, 'evobot_logic']),
]);

// Problems a child can make while building, each with a sentence in blocks/msg (EVOBOT_PROBLEM_<code>).
const PROBLEM_CODES = ['EMPTY_SLOT', 'TWO_PROGRAMS', 'NO_NAME', 'BAD_NAME', 'BUILT_IN_NAME', 'SAME_NAME'];

/** A problem in a workspace, naming the block (the app highlights it, the CLI prints it). */
class BlocksError extends Error {
  /** `problem` ({code, args}) lets blocks/problems.js say it to a child in their language. */
  constructor(block, detail, problem = {}) {
    const word = block && wordForBlockType(block.type);
    const what = block ? `block '${block.id || '?'}' (${block.type}${typeof word === 'string' ? `, '${word}'` : ''})` : 'workspace';
    super(`${what}: ${detail}`);
    this.name = 'BlocksError';
    this.userFacing = true;
    this.blockId = block && block.id;
    this.blockType = block && block.type;
    this.detail = detail;
    if (problem.code !== undefined && !PROBLEM_CODES.includes(problem.code)) throw new Error(`unknown problem code '${problem.code}'`);
    this.code = problem.code;
    this.args = problem.args || [];
  }
}

// ---------------------------------------------------------------- AST → workspace

/** Hands out block ids: the AST node's own id when it has an unused one, else b1, b2, … */
function createIdSource() {
  const used = new Set();
  let counter = 0;
  return (node) => {
    if (node && typeof node.id === 'string' && node.id && !used.has(node.id)) {
      used.add(node.id);
      return node.id;
    }
    let id;
    do id = `b${++counter}`; while (used.has(id));
    used.add(id);
    return id;
  };
}

/**
 * The workspace JSON (Blockly.serialization.workspaces format) for a Program AST: the
 * program block holding the body, then one definition block per procedure, in a column.
 * With `placeLike` (the workspace JSON being replaced), stacks the child had placed keep
 * their places.
 */
function astToWorkspace(program, { placeLike } = {}) {
  if (!program || program.type !== 'Program') throw new TypeError('astToWorkspace expects a Program AST');
  const nextId = createIdSource();
  const variables = new Map();
  const variableId = (name) => {
    if (!variables.has(name)) variables.set(name, `var-${name}`);
    return variables.get(name);
  };
  const paramsOf = new Map(program.procedures.map((p) => [p.name, p.params]));

  function stack(statements) {
    const blocks = statements.map(statementBlock);
    for (let i = blocks.length - 2; i >= 0; i--) blocks[i].next = { block: blocks[i + 1] };
    return blocks[0];
  }

  function withBody(block, name, statements) {
    const first = stack(statements || []);
    if (first) block.inputs = { ...block.inputs, [name]: { block: first } };
    return block;
  }

  // The block's id is taken before its children's, so ids read top-down.
  function blockOf(node, type, extra = () => ({})) {
    const block = { type, id: nextId(node) };
    return Object.assign(block, extra());
  }

  /** A value input: the expression as a shadow when the slot's default can hold it, else a block over the default. */
  function valueInput(blockType, inputName, expr) {
    const shadow = shadowFor(blockType, inputName);
    if (shadow && fillShadow(shadow, expr)) return { shadow: { ...shadow, id: nextId(expr) } };
    const input = { block: expressionBlock(expr) };
    if (shadow) input.shadow = { ...shadow, id: nextId(null) };
    return input;
  }

  // The block of an Action or Sensor node; the word's argument goes into the block's slot.
  function primitiveBlockOf(node, kind) {
    const withArg = node.arg != null;
    const entry = blockForWord(node.name, withArg);
    if (!entry || entry.kind !== kind) throw new TypeError(`no block for the ${kind} '${node.name}'${withArg ? ' with an argument' : ''}`);
    const block = blockOf(node, entry.type);
    if (entry.input) block.inputs = { [entry.input]: valueInput(entry.type, entry.input, node.arg) };
    return block;
  }

  function statementBlock(node) {
    switch (node.type) {
      case 'Action':
        return primitiveBlockOf(node, 'action');
      case 'If':
        return withBody(blockOf(node, 'evobot_if', () => ({ inputs: { COND: valueInput('evobot_if', 'COND', node.cond) } })), 'DO', node.then);
      case 'IfElse': {
        const block = blockOf(node, 'evobot_ifelse', () => ({ inputs: { COND: valueInput('evobot_ifelse', 'COND', node.cond) } }));
        return withBody(withBody(block, 'DO', node.then), 'ELSE', node.else);
      }
      case 'Repeat':
        return withBody(blockOf(node, 'evobot_repeat', () => ({ inputs: { TIMES: valueInput('evobot_repeat', 'TIMES', node.count) } })), 'DO', node.body);
      case 'Forever':
        return withBody(blockOf(node, 'evobot_forever'), 'DO', node.body);
      case 'While':
        return withBody(blockOf(node, 'evobot_while', () => ({ inputs: { COND: valueInput('evobot_while', 'COND', node.cond) } })), 'DO', node.body);
      case 'Call': {
        const params = paramsOf.get(node.name);
        if (!params) throw new TypeError(`call to '${node.name}', which the program does not define`);
        if (params.length !== node.args.length) {
          throw new TypeError(`call to '${node.name}' with ${node.args.length} inputs; the procedure takes ${params.length}`);
        }
        const block = blockOf(node, 'procedures_callnoreturn', () => ({ extraState: { name: node.name, params: [...params] } }));
        if (node.args.length) {
          block.inputs = Object.fromEntries(node.args.map((arg, i) => [`ARG${i}`, valueInput(block.type, `ARG${i}`, arg)]));
        }
        return block;
      }
      case 'Set':
        return blockOf(node, 'variables_set', () => ({
          fields: { VAR: { id: variableId(node.name) } },
          inputs: { VALUE: valueInput('variables_set', 'VALUE', node.value) },
        }));
      default:
        throw new TypeError(`unknown statement node type '${node.type}'`);
    }
  }

  function expressionBlock(node) {
    switch (node.type) {
      case 'Number':
        return blockOf(node, 'math_number', () => ({ fields: { NUM: node.value } }));
      case 'Bool':
        return blockOf(node, 'logic_boolean', () => ({ fields: { BOOL: node.value ? 'TRUE' : 'FALSE' } }));
      case 'Colour':
        if (!COLOURS.has(node.name)) throw new TypeError(`unknown colour '${node.name}'`);
        return blockOf(node, 'evobot_colour_pick', () => ({ fields: { COLOUR: node.name } }));
      case 'Sensor':
        return primitiveBlockOf(node, 'reporter');
      case 'Var':
        return blockOf(node, 'variables_get', () => ({ fields: { VAR: { id: variableId(node.name) } } }));
      case 'Binary': {
        const type = BINARY_BLOCK.get(node.op);
        if (!type) throw new TypeError(`unknown operator '${node.op}'`);
        return blockOf(node, type, () => ({
          fields: { OP: node.op },
          inputs: { A: valueInput(type, 'A', node.left), B: valueInput(type, 'B', node.right) },
        }));
      }
      case 'Not':
        return blockOf(node, 'evobot_not', () => ({ inputs: { BOOL: valueInput('evobot_not', 'BOOL', node.arg) } }));
      case 'Random':
        return blockOf(node, 'evobot_random', () => ({ inputs: { MAX: valueInput('evobot_random', 'MAX', node.max) } }));
      default:
        throw new TypeError(`unknown expression node type '${node.type}'`);
    }
  }

  // The program block stands for the Program node itself, so it keeps the Program's id.
  const top = [withBody(blockOf(program, 'evobot_program'), 'DO', program.body)];
  for (const procedure of program.procedures) {
    top.push(withBody(blockOf(procedure, 'procedures_defnoreturn', () => ({
      fields: { NAME: procedure.name },
      extraState: { params: procedure.params.map((name) => ({ name, id: variableId(name) })) },
    })), 'STACK', procedure.body));
  }
  const previousTops = placeLike && placeLike.blocks && Array.isArray(placeLike.blocks.blocks) ? placeLike.blocks.blocks : null;
  if (previousTops) keepPlacement(top, previousTops.filter((b) => b && typeof b === 'object'));
  else arrangeColumn(top);
  const workspace = { blocks: { languageVersion: 0, blocks: top } };
  if (variables.size) workspace.variables = [...variables].map(([name, id]) => ({ name, id }));
  return workspace;
}

/** Puts a literal into a copy-in-place shadow when that shadow type can show it exactly; false otherwise. */
function fillShadow(shadow, expr) {
  if (shadow.type === 'math_number' && expr.type === 'Number') {
    shadow.fields = { NUM: expr.value };
    return true;
  }
  if (shadow.type === 'evobot_angle' && expr.type === 'Number' && expr.value >= 0 && expr.value <= 360) {
    shadow.fields = { ANGLE: expr.value };
    return true;
  }
  if (shadow.type === 'evobot_colour_pick' && expr.type === 'Colour' && COLOURS.has(expr.name)) {
    shadow.fields = { COLOUR: expr.name };
    return true;
  }
  return false;
}

// ---------------------------------------------------------------- workspace → AST

function isDisabled(block) {
  return block.enabled === false || (Array.isArray(block.disabledReasons) && block.disabledReasons.length > 0);
}

// Names typed into blocks follow the language's canonical form: lower case, '-' for '_' and
// spaces; then they must be words the parser reads back as names (a letter first, then
// letters, digits, '-', '?' or '.'), and a procedure may not take a built-in word.
const NAME = /^[\p{L}-][\p{L}\p{N}\-?.]*$/u;

function canonicalName(block, text, what) {
  const name = String(text == null ? '' : text).trim().toLowerCase().replace(/[\s_]+/g, '-');
  if (!name) throw new BlocksError(block, `the ${what} has no name`, { code: 'NO_NAME' });
  if (!NAME.test(name)) {
    throw new BlocksError(block, `'${text}' cannot be a ${what} name (use letters, digits and '-', starting with a letter)`,
      { code: 'BAD_NAME', args: [String(text).trim()] });
  }
  if (what === 'procedure' && builtIn(name)) {
    throw new BlocksError(block, `'${name}' is a built-in word of the language; pick another name for the procedure`,
      { code: 'BUILT_IN_NAME', args: [name] });
  }
  return name;
}

/**
 * The Program AST of a workspace JSON. The program block's contents are the body; every
 * procedure definition block is a procedure; other loose stacks are scratch space and
 * are left out, as in Scratch. Disabled statement blocks are skipped.
 */
function workspaceToAst(workspace) {
  checkWorkspaceShape(workspace);
  const tops = workspace.blocks && workspace.blocks.blocks;
  const variableNames = new Map((workspace.variables || []).map((v) => [v.id, v.name]));

  function variableName(block) {
    const field = block.fields && block.fields.VAR;
    const name = field && (field.id !== undefined ? variableNames.get(field.id) : field.name);
    if (name === undefined) throw new BlocksError(block, 'its variable is missing (no such variable id in the workspace)');
    return canonicalName(block, name, 'variable');
  }

  function child(block, inputName, required) {
    const input = block.inputs && block.inputs[inputName];
    const target = input && (input.block || input.shadow);
    if (!target) {
      if (required) throw new BlocksError(block, `the ${inputName} slot is empty`, { code: 'EMPTY_SLOT', args: [inputName] });
      return undefined;
    }
    return expression(target);
  }

  function statements(input) {
    const list = [];
    for (let block = input && input.block; block; block = block.next && block.next.block) {
      if (!isDisabled(block)) list.push(statement(block));
    }
    return list;
  }

  const body = (block, name) => statements(block.inputs && block.inputs[name]);
  const node = (block, fields) => {
    if (block.id !== undefined) fields.id = block.id;
    return fields;
  };

  // An action or reporter block: its word, and its argument when the block has a slot for one.
  function primitiveNode(block, entry, type) {
    const result = node(block, { type, name: entry.word });
    if (entry.input) result.arg = child(block, entry.input, true);
    return result;
  }

  function statement(block) {
    const entry = primitiveBlock(block.type);
    if (entry) {
      if (entry.kind !== 'action') throw new BlocksError(block, 'this reporter block must sit in a slot, not in a stack of statements');
      return primitiveNode(block, entry, 'Action');
    }
    switch (block.type) {
      case 'evobot_if':
        return node(block, { type: 'If', cond: child(block, 'COND', true), then: body(block, 'DO') });
      case 'evobot_ifelse':
        return node(block, { type: 'IfElse', cond: child(block, 'COND', true), then: body(block, 'DO'), else: body(block, 'ELSE') });
      case 'evobot_repeat':
        return node(block, { type: 'Repeat', count: child(block, 'TIMES', true), body: body(block, 'DO') });
      case 'evobot_forever':
        return node(block, { type: 'Forever', body: body(block, 'DO') });
      case 'evobot_while':
        return node(block, { type: 'While', cond: child(block, 'COND', true), body: body(block, 'DO') });
      case 'variables_set':
        return node(block, { type: 'Set', name: variableName(block), value: child(block, 'VALUE', true) });
      case 'procedures_callnoreturn': {
        const state = block.extraState || {};
        const params = state.params === undefined ? [] : state.params;
        if (!Array.isArray(params)) throw new BlocksError(block, 'extraState.params must be a list of parameter names');
        return node(block, {
          type: 'Call',
          name: canonicalName(block, state.name, 'procedure'),
          args: params.map((_, i) => child(block, `ARG${i}`, true)),
        });
      }
      default:
        throw new BlocksError(block, isExpressionType(block.type)
          ? 'this value block must sit in a slot, not in a stack of statements'
          : 'this block is not part of the behaviour language');
    }
  }

  function expression(block) {
    const entry = primitiveBlock(block.type);
    if (entry) {
      if (entry.kind !== 'reporter') throw new BlocksError(block, 'this statement block cannot sit in a value slot');
      return primitiveNode(block, entry, 'Sensor');
    }
    const fields = block.fields || {};
    switch (block.type) {
      case 'math_number':
      case 'evobot_angle': {
        const raw = block.type === 'math_number' ? fields.NUM : fields.ANGLE;
        const value = typeof raw === 'number' || (typeof raw === 'string' && raw.trim() !== '') ? Number(raw) : NaN;
        if (!Number.isFinite(value)) throw new BlocksError(block, `'${raw}' is not a number`);
        return node(block, { type: 'Number', value });
      }
      case 'logic_boolean':
        if (fields.BOOL !== 'TRUE' && fields.BOOL !== 'FALSE') throw new BlocksError(block, `BOOL must be TRUE or FALSE, got '${fields.BOOL}'`);
        return node(block, { type: 'Bool', value: fields.BOOL === 'TRUE' });
      case 'evobot_colour_pick':
        if (!COLOURS.has(fields.COLOUR)) throw new BlocksError(block, `'${fields.COLOUR}' is not a colour name (${[...COLOURS].join(', ')})`);
        return node(block, { type: 'Colour', name: fields.COLOUR });
      case 'variables_get':
        return node(block, { type: 'Var', name: variableName(block) });
      case 'evobot_arithmetic':
      case 'evobot_compare':
      case 'evobot_logic':
        if (BINARY_BLOCK.get(fields.OP) !== block.type) throw new BlocksError(block, `'${fields.OP}' is not one of its operators`);
        return node(block, { type: 'Binary', op: fields.OP, left: child(block, 'A', true), right: child(block, 'B', true) });
      case 'evobot_not':
        return node(block, { type: 'Not', arg: child(block, 'BOOL', true) });
      case 'evobot_random':
        return node(block, { type: 'Random', max: child(block, 'MAX', true) });
      default:
        throw new BlocksError(block, STATEMENT_TYPES.has(block.type)
          ? 'this statement block cannot sit in a value slot'
          : 'this block is not part of the behaviour language');
    }
  }

  const enabledTops = (tops || []).filter((block) => !isDisabled(block));
  const programs = enabledTops.filter((block) => block.type === 'evobot_program');
  if (programs.length > 1) {
    throw new BlocksError(programs[1], 'there is more than one program block; keep just one', { code: 'TWO_PROGRAMS' });
  }
  for (const block of enabledTops) {
    if (block.type === 'procedures_defreturn') throw new BlocksError(block, 'procedures that report a value are not part of the behaviour language');
  }
  const procedures = [];
  const seen = new Set();
  for (const block of enabledTops.filter((b) => b.type === 'procedures_defnoreturn')) {
    const name = canonicalName(block, block.fields && block.fields.NAME, 'procedure');
    if (seen.has(name)) throw new BlocksError(block, `a second procedure called '${name}'`, { code: 'SAME_NAME', args: [name] });
    seen.add(name);
    const params = (block.extraState && block.extraState.params) || [];
    if (!Array.isArray(params)) throw new BlocksError(block, 'extraState.params must be a list of parameters');
    const paramNames = params.map((p) => canonicalName(block, typeof p === 'string' ? p : p && p.name, 'parameter'));
    procedures.push(node(block, { type: 'Procedure', name, params: paramNames, body: body(block, 'STACK') }));
  }
  if (programs.length === 0) return { type: 'Program', body: [], procedures };
  return node(programs[0], { type: 'Program', body: body(programs[0], 'DO'), procedures });
}

const STATEMENT_TYPES = new Set(['evobot_if', 'evobot_ifelse', 'evobot_repeat', 'evobot_forever', 'evobot_while',
  'variables_set', 'procedures_callnoreturn']);
const EXPRESSION_TYPES = new Set(['math_number', 'evobot_angle', 'logic_boolean', 'evobot_colour_pick', 'variables_get',
  'evobot_arithmetic', 'evobot_compare', 'evobot_logic', 'evobot_not', 'evobot_random']);

function isExpressionType(type) {
  return EXPRESSION_TYPES.has(type);
}

module.exports = { astToWorkspace, workspaceToAst, BlocksError, PROBLEM_CODES };
