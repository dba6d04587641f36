'use strict';
// AST → canonical text: lower case, '-', no ROBOT:: prefix, one command per line, two-space
// indentation for nested blocks, and only the parentheses the grammar needs. Parsing the output
// gives the same AST back (locations aside), so print(parse(print(parse(t)))) === print(parse(t)).

const INDENT = '  ';
const INLINE_LIMIT = 60;
// Binding strength of each operator; a higher level binds tighter (see the parser).
const LEVEL = { or: 1, and: 2, '<': 4, '>': 4, '=': 4, '<=': 4, '>=': 4, '!=': 4, '+': 5, '-': 5, '*': 6, '/': 6 };
const NOT_LEVEL = 3;
const PRIMARY_LEVEL = 7;

function formatNumber(value) {
  return Object.is(value, -0) ? '-0' : String(value); // String(-0) is '0'
}

/** Text of an expression placed where operators below `min` would need parentheses. */
function printExpr(expr, min = 1) {
  switch (expr.type) {
    case 'Number': return formatNumber(expr.value);
    case 'Bool': return expr.value ? 'true' : 'false';
    case 'Colour': return expr.name;
    case 'Var': return `:${expr.name}`;
    case 'Sensor': return expr.arg ? `${expr.name} ${printExpr(expr.arg, PRIMARY_LEVEL)}` : expr.name;
    case 'Random': return `random ${printExpr(expr.max, PRIMARY_LEVEL)}`;
    case 'Not': return wrap(`not ${printExpr(expr.arg, NOT_LEVEL)}`, NOT_LEVEL < min);
    case 'Binary': {
      const level = LEVEL[expr.op];
      const text = `${printExpr(expr.left, level)} ${expr.op} ${printExpr(expr.right, level + 1)}`;
      return wrap(text, level < min);
    }
    default: throw new Error(`print: unknown expression type '${expr.type}'`);
  }
}

function wrap(text, needed) {
  return needed ? `(${text})` : text;
}

// One-line form of a statement that contains no block, or null.
function simpleStatement(stmt) {
  switch (stmt.type) {
    case 'Action': return stmt.arg ? `${stmt.name} ${printExpr(stmt.arg)}` : stmt.name;
    case 'Call': return [stmt.name, ...stmt.args.map((a) => printExpr(a))].join(' ');
    case 'Set': return `set ${stmt.name} ${printExpr(stmt.value)}`;
    default: return null;
  }
}

// `[ a b ]` when every command is simple and the line stays short, else null.
function inlineBlock(body) {
  const parts = body.map(simpleStatement);
  if (parts.some((p) => p === null)) return null;
  const text = parts.length ? `[ ${parts.join(' ')} ]` : '[ ]';
  return text.length <= INLINE_LIMIT ? text : null;
}

function blockLines(body, depth) {
  return body.flatMap((stmt) => statementLines(stmt, depth));
}

// A statement's head followed by one or more blocks, inline when all of them fit.
function withBlocks(head, blocks, depth) {
  const pad = INDENT.repeat(depth);
  const inline = blocks.map(inlineBlock);
  if (inline.every((b) => b !== null)) return [`${pad}${head} ${inline.join(' ')}`];
  const lines = [];
  blocks.forEach((body, i) => {
    const opening = i === 0 ? `${pad}${head} [` : `${pad}] [`;
    lines.push(opening, ...blockLines(body, depth + 1));
  });
  lines.push(`${pad}]`);
  return lines;
}

function statementLines(stmt, depth) {
  const simple = simpleStatement(stmt);
  if (simple !== null) return [INDENT.repeat(depth) + simple];
  switch (stmt.type) {
    case 'If': return withBlocks(`if ${printExpr(stmt.cond)}`, [stmt.then], depth);
    case 'IfElse': return withBlocks(`ifelse ${printExpr(stmt.cond)}`, [stmt.then, stmt.else], depth);
    case 'Repeat': return withBlocks(`repeat ${printExpr(stmt.count)}`, [stmt.body], depth);
    case 'Forever': return withBlocks('forever', [stmt.body], depth);
    case 'While': return withBlocks(`while ${printExpr(stmt.cond)}`, [stmt.body], depth);
    default: throw new Error(`print: unknown statement type '${stmt.type}'`);
  }
}

function procedureLines(proc) {
  const head = ['to', proc.name, ...proc.params.map((p) => `:${p}`)].join(' ');
  return [head, ...blockLines(proc.body, 1), 'end'];
}

/** Canonical text of a Program AST (procedures first, then the main commands). */
function print(program) {
  const sections = program.procedures.map((p) => procedureLines(p).join('\n'));
  if (program.body.length) sections.push(blockLines(program.body, 0).join('\n'));
  return sections.length ? sections.join('\n\n') + '\n' : '';
}

module.exports = { print, printExpr };
