'use strict';
// Text → Program AST (docs/language.md). A recursive-descent parser in the Logo style:
// a procedure call takes as many inputs as its definition has parameters, so definitions
// are collected first and may appear anywhere at top level.
const { LangError, rememberSource } = require('./errors');
const { tokenize } = require('./tokenizer');
const { builtIn, builtInWords } = require('./vocabulary');
const { closestWord } = require('./words');
const { said, sayPhrase } = require('./error-words');

const COMPARISONS = new Set(['<', '>', '=', '<=', '>=', '!=']);
const VALUE_KEYWORDS = new Set(['not', 'random', 'true', 'false']); // keywords that start an expression
// The binary operators of each precedence level (binaryLevel): plain functions, made once.
const isOr = (t) => t.type === 'word' && t.word === 'or';
const isAnd = (t) => t.type === 'word' && t.word === 'and';
const isComparison = (t) => t.type === 'op' && COMPARISONS.has(t.text);
const isSum = (t) => t.type === 'op' && (t.text === '+' || t.text === '-');
const isProduct = (t) => t.type === 'op' && (t.text === '*' || t.text === '/');
// A token after an operand that makes it part of a longer expression: any operator, `and`, `or`.
const continuesExpression = (t) => t.type === 'op' || isOr(t) || isAnd(t);
// Deeper nesting than this is surely a mistake, and would otherwise overflow the JS stack.
const MAX_NESTING = 200;

const startsLikeAName = (word) => word[0] !== '-';
const ARG_WORDS = { degrees: 'argumentDegrees', ms: 'argumentMs', colour: 'argumentColour' };
const KIND_WORDS = { keyword: 'kindKeyword', action: 'kindAction', reporter: 'kindReporter', colour: 'kindColour', 'colour-sensor': 'kindColourSensor' };

/** What the parser found where it expected something else, as a phrase (error-words.js). */
function describe(token) {
  if (token.type === 'eof') return said('foundEnd');
  if (token.type === 'number') return said('foundNumber', { text: token.text });
  if (token.type === 'var') return said('foundVariable', { text: token.text });
  return said('foundText', { text: token.text });
}

const inputCount = (n) => (n === 1 ? said('oneInput') : said('inputs', { n }));
const argumentAfter = (kind, text) => said('whatArgument', { argument: said(ARG_WORDS[kind]), text });

class Parser {
  constructor(tokens, source) {
    this.source = source;
    this.tokens = tokens;
    this.pos = 0;
    this.procedures = this.collectProcedures();
    this.lastStatement = null;
    this.nesting = 0;
    // Each level's operand parser, made once per parse rather than at every expression.
    this.andLevel = () => this.parseAnd();
    this.notLevel = () => this.parseNot();
    this.sumLevel = () => this.parseSum();
    this.productLevel = () => this.parseProduct();
    this.unaryLevel = () => this.parseUnary();
  }

  // One nesting level deeper at `token` (blocks, parentheses, prefix operators, operator chains).
  deeper(token) {
    if (++this.nesting > MAX_NESTING) throw this.tooDeep(token);
  }

  // Runs parse() one nesting level deeper.
  nested(token, parse) {
    this.deeper(token);
    const result = parse();
    this.nesting--;
    return result;
  }

  tooDeep(token) {
    return this.fail(token, said('tooDeep', { max: MAX_NESTING }), 'less nesting');
  }

  peek() { return this.tokens[this.pos]; }
  advance() { return this.tokens[this.pos++]; }
  isWord(token, word) { return token.type === 'word' && token.word === word; }
  // A token's position, made once per token and shared by the nodes it starts (as its meaning
  // is): the evolver parses thousands of programs from the same pre-tokenized terminals.
  loc(token) {
    if (token.loc === undefined) token.loc = { line: token.line, col: token.col };
    return token.loc;
  }

  // What a word token means, looked up once per token (the parser asks several times).
  meaningOf(token) {
    if (token.meaning === undefined) token.meaning = builtIn(token.word);
    return token.meaning;
  }

  // phrase: what went wrong (error-words.js); expected: what would have been right, a phrase or English text.
  fail(token, phrase, expected) {
    const expectedText = typeof expected === 'object' ? sayPhrase(expected) : expected;
    return new LangError(sayPhrase(phrase), { line: token.line, col: token.col, expected: expectedText, source: this.source, said: phrase });
  }

  // A typo is the likeliest reason for an unexpected word, so say so when the word is unknown.
  expected(token, what) {
    if (token.type === 'word' && !this.meaningOf(token) && !this.procedures.has(token.word)) return this.unknownWord(token, what);
    return this.fail(token, said('expected', { what, found: describe(token) }), what);
  }

  // `_0` and `—` spell '-0' and '-': printed canonically they would read as a number or an operator.
  badName(token, what) {
    return this.fail(token, said('badName', { text: token.text, what: said(what), word: token.word }), 'a name that starts with a letter');
  }

  // ---- procedures (pre-scan: names and parameter counts) ----

  collectProcedures() {
    const procedures = new Map();
    for (let i = 0; i < this.tokens.length; i++) {
      if (!this.isWord(this.tokens[i], 'to')) continue;
      const nameToken = this.tokens[i + 1];
      if (nameToken.type !== 'word') throw this.expected(nameToken, said('whatProcedureName'));
      const name = nameToken.word;
      const clash = builtIn(name);
      if (clash) {
        throw this.fail(nameToken, said('builtInProcedureName', { text: nameToken.text, kind: said(KIND_WORDS[clash.kind]) }), 'a procedure name');
      }
      if (!startsLikeAName(name)) throw this.badName(nameToken, 'aProcedure');
      if (procedures.has(name)) {
        const first = procedures.get(name).loc;
        throw this.fail(nameToken, said('procedureTwice', { name, line: first.line, col: first.col }), 'a new procedure name');
      }
      const params = [];
      const seen = new Set(); // a Set, not params.includes: 40,000 parameters must not cost 40,000²
      for (let j = i + 2; this.tokens[j].type === 'var'; j++) {
        const param = this.tokens[j].word;
        if (seen.has(param)) throw this.fail(this.tokens[j], said('parameterTwice', { name, param }), 'a new parameter name');
        params.push(param);
        seen.add(param);
      }
      procedures.set(name, { name, params, loc: this.loc(this.tokens[i]) });
    }
    return procedures;
  }

  // ---- program structure ----

  parseProgram() {
    const body = [];
    const procedures = [];
    for (;;) {
      const token = this.peek();
      if (token.type === 'eof') break;
      if (this.isWord(token, 'to')) procedures.push(this.parseProcedure());
      else if (this.isWord(token, 'end')) throw this.fail(token, said('endWithoutTo'), 'a command or a procedure definition');
      else if (token.type === ']') throw this.fail(token, said('unopened'), said('whatCommand'));
      else body.push(this.parseStatement());
    }
    const program = { type: 'Program', body, procedures };
    if (this.source) rememberSource(program, this.source); // runtime errors name the file too
    return program;
  }

  parseProcedure() {
    const start = this.advance();
    const name = this.advance().word;
    const params = [];
    while (this.peek().type === 'var') params.push(this.advance().word);
    const body = [];
    this.lastStatement = null;
    for (;;) {
      const token = this.peek();
      if (this.isWord(token, 'end')) break;
      if (token.type === 'eof' || this.isWord(token, 'to')) {
        throw this.expected(token, said('whatEnd', { name, line: start.line, col: start.col }));
      }
      if (token.type === ']') throw this.fail(token, said('unopened'), said('whatCommand'));
      body.push(this.parseStatement());
    }
    this.advance();
    this.lastStatement = null;
    return { type: 'Procedure', name, params, body, loc: this.loc(start) };
  }

  parseBlock(owner) {
    const open = this.peek();
    if (open.type !== '[') throw this.expected(open, said('whatBlockStart', { owner }));
    this.deeper(open); // not nested(): no closure per block
    const body = this.blockBody(open);
    this.nesting--;
    return body;
  }

  blockBody(open) {
    this.advance();
    const body = [];
    this.lastStatement = null;
    for (;;) {
      const token = this.peek();
      if (token.type === ']') break;
      if (token.type === 'eof' || this.isWord(token, 'end') || this.isWord(token, 'to')) {
        throw this.expected(token, said('whatBlockClose', { line: open.line, col: open.col }));
      }
      body.push(this.parseStatement());
    }
    this.advance();
    this.lastStatement = null;
    return body;
  }

  // ---- statements ----

  parseStatement() {
    const token = this.peek();
    const statement = this.statementAt(token);
    this.lastStatement = statement;
    return statement;
  }

  statementAt(token) {
    if (token.type === 'number') {
      throw this.fail(token, said('numberStartsCommand', { hint: this.tooManyInputsHint() }), said('whatCommand'));
    }
    if (token.type === 'var') {
      throw this.fail(token, said('variableAsCommand', { found: describe(token), word: token.word }), said('whatCommand'));
    }
    if (token.type !== 'word') throw this.expected(token, said('whatCommand'));
    const meaning = this.meaningOf(token);
    if (meaning && meaning.kind === 'keyword') return this.keywordStatement(token);
    if (meaning && meaning.kind === 'action') return this.parseAction(meaning.entry);
    if (this.procedures.has(token.word)) return this.parseCall(this.procedures.get(token.word));
    if (meaning && (meaning.kind === 'reporter' || meaning.kind === 'colour-sensor')) {
      const example = meaning.entry && meaning.entry.arg ? `${meaning.entry.name} ${meaning.entry.arg.example}` : token.word;
      throw this.fail(token, said('sensorAsCommand', { text: token.text, example }), said('whatCommand'));
    }
    if (meaning) throw this.fail(token, said('colourAsCommand', { text: token.text }), said('whatCommand'));
    throw this.unknownWord(token, said('whatCommand'));
  }

  tooManyInputsHint() {
    const last = this.lastStatement;
    if (!last) return '';
    if (last.type === 'Call') {
      const { params } = this.procedures.get(last.name);
      if (!params.length) return said('hintCallNoInputs', { name: last.name });
      return said('hintCallInputs', { name: last.name, inputs: inputCount(params.length), params: params.map((p) => ':' + p).join(' ') });
    }
    if (last.type === 'Action') return said(last.arg ? 'hintActionNumber' : 'hintActionNoNumber', { name: last.name });
    return '';
  }

  unknownWord(token, expected) {
    const known = [...builtInWords(), ...this.procedures.keys()];
    const guess = closestWord(token.word, known);
    return this.fail(token, guess ? said('unknownWordGuess', { word: token.text, guess }) : said('unknownWord', { word: token.text }), expected);
  }

  keywordStatement(token) {
    switch (token.word) {
      case 'if': return this.parseIf(false);
      case 'ifelse': return this.parseIf(true);
      case 'repeat': return this.parseRepeat();
      case 'forever': return this.parseForever();
      case 'while': return this.parseWhile();
      case 'set': return this.parseSet();
      case 'to': throw this.fail(token, said('procedureInBlock'), said('whatCommand'));
      case 'end': throw this.fail(token, said('endWithoutTo'), said('whatCommand'));
      default: throw this.fail(token, said('cannotStartCommand', { text: token.text }), said('whatCommand'));
    }
  }

  parseAction(entry) {
    const token = this.advance();
    const node = { type: 'Action', name: entry.name, loc: this.loc(token) };
    if (entry.arg) {
      if (this.startsExpression(this.peek())) node.arg = this.parseExpression();
      else if (!entry.arg.optional) throw this.expected(this.peek(), argumentAfter(entry.arg.kind, token.text));
    }
    return node;
  }

  parseCall(proc) {
    const token = this.advance();
    const args = [];
    for (const param of proc.params) {
      if (!this.startsExpression(this.peek())) {
        const phrase = said('callMissingInput', {
          name: proc.name, inputs: inputCount(proc.params.length), params: proc.params.map((p) => ':' + p).join(' '), got: args.length, param, found: describe(this.peek()),
        });
        throw this.fail(this.peek(), phrase, `a value for :${param}`);
      }
      args.push(this.parseExpression());
    }
    return { type: 'Call', name: proc.name, args, loc: this.loc(token) };
  }

  parseCondition(keyword) {
    if (!this.startsExpression(this.peek())) throw this.expected(this.peek(), said('whatCondition', { keyword }));
    return this.parseExpression();
  }

  parseIf(withElse) {
    const token = this.advance();
    const keyword = withElse ? 'ifelse' : 'if';
    const cond = this.parseCondition(keyword);
    const then = this.parseBlock(keyword);
    if (!withElse) return { type: 'If', cond, then, loc: this.loc(token) };
    const otherwise = this.parseBlock('ifelse … [ … ]');
    return { type: 'IfElse', cond, then, else: otherwise, loc: this.loc(token) };
  }

  parseRepeat() {
    const token = this.advance();
    if (!this.startsExpression(this.peek())) throw this.expected(this.peek(), said('whatRepeatCount'));
    const count = this.parseExpression();
    return { type: 'Repeat', count, body: this.parseBlock('repeat'), loc: this.loc(token) };
  }

  parseForever() {
    const token = this.advance();
    return { type: 'Forever', body: this.parseBlock('forever'), loc: this.loc(token) };
  }

  // `while cond [ … ]`, or NetLogo's `while [ cond ] [ … ]`.
  parseWhile() {
    const token = this.advance();
    let cond;
    if (this.peek().type === '[') {
      const open = this.advance();
      cond = this.parseCondition('while');
      if (this.peek().type !== ']') throw this.expected(this.peek(), said('whatConditionClose', { line: open.line, col: open.col }));
      this.advance();
    } else {
      cond = this.parseCondition('while');
    }
    return { type: 'While', cond, body: this.parseBlock('while'), loc: this.loc(token) };
  }

  parseSet() {
    const token = this.advance();
    const nameToken = this.peek();
    if (nameToken.type === 'var') {
      throw this.fail(nameToken, said('setWithColon', { word: nameToken.word }), 'a variable name');
    }
    if (nameToken.type !== 'word') throw this.expected(nameToken, said('whatVariableName'));
    if (builtIn(nameToken.word)) {
      throw this.fail(nameToken, said('builtInVariableName', { text: nameToken.text }), 'a variable name');
    }
    if (!startsLikeAName(nameToken.word)) throw this.badName(nameToken, 'aVariable');
    this.advance();
    if (!this.startsExpression(this.peek())) throw this.expected(this.peek(), said('whatValueFor', { name: nameToken.word }));
    return { type: 'Set', name: nameToken.word, value: this.parseExpression(), loc: this.loc(token) };
  }

  // ---- expressions (lowest precedence first) ----

  startsExpression(token) {
    if (token.type === 'number' || token.type === 'var' || token.type === '(') return true;
    if (token.type === 'op') return token.text === '-';
    if (token.type !== 'word') return false;
    const meaning = this.meaningOf(token);
    if (!meaning) return false;
    if (meaning.kind === 'keyword') return VALUE_KEYWORDS.has(token.word);
    return meaning.kind !== 'action';
  }

  parseExpression() {
    // The commonest expression, a lone reporter without an argument (`food-ahead?`), is the
    // node the climb through every precedence level below would give, made without the climb.
    const token = this.peek();
    if (token.type === 'word' && !continuesExpression(this.tokens[this.pos + 1])) {
      const meaning = this.meaningOf(token);
      if (meaning && meaning.kind === 'reporter' && !meaning.entry.arg) {
        this.advance();
        return { type: 'Sensor', name: meaning.entry.name, loc: this.loc(token) };
      }
    }
    return this.parseOr();
  }

  // Left-associative chain `a op b op c`; each operator makes the tree one level deeper, so it
  // counts as nesting too (the compiler and printer recurse over the tree).
  binaryLevel(parseOperand, matches) {
    let left = parseOperand();
    let chain = 0;
    while (matches(this.peek())) {
      const op = this.advance();
      this.deeper(op);
      chain++;
      const right = parseOperand();
      left = { type: 'Binary', op: op.type === 'word' ? op.word : op.text, left, right, loc: left.loc };
    }
    this.nesting -= chain;
    return left;
  }

  parseOr() {
    return this.binaryLevel(this.andLevel, isOr);
  }

  parseAnd() {
    return this.binaryLevel(this.notLevel, isAnd);
  }

  parseNot() {
    const token = this.peek();
    if (!this.isWord(token, 'not')) return this.parseComparison();
    this.advance();
    return { type: 'Not', arg: this.parseOperand(() => this.parseNot(), "'not'"), loc: this.loc(token) };
  }

  parseComparison() {
    return this.binaryLevel(this.sumLevel, isComparison);
  }

  parseSum() {
    return this.binaryLevel(this.productLevel, isSum);
  }

  parseProduct() {
    return this.binaryLevel(this.unaryLevel, isProduct);
  }

  // An operand that must be there: a clear error instead of a confusing one further on.
  parseOperand(parse, after) {
    if (!this.startsExpression(this.peek())) throw this.expected(this.peek(), said('whatValueAfter', { after }));
    return this.nested(this.peek(), parse);
  }

  parseUnary() {
    const token = this.peek();
    if (token.type === 'op' && token.text === '-') {
      this.advance();
      const operand = this.parseOperand(() => this.parseUnary(), "'-'");
      if (operand.type === 'Number') return { type: 'Number', value: -operand.value, loc: this.loc(token) };
      return { type: 'Binary', op: '-', left: { type: 'Number', value: 0, loc: this.loc(token) }, right: operand, loc: this.loc(token) };
    }
    return this.parsePrimary();
  }

  parsePrimary() {
    const token = this.peek();
    const loc = this.loc(token);
    if (token.type === 'number') {
      this.advance();
      if (!Number.isFinite(token.value)) throw this.fail(token, said('numberTooLarge', { text: token.text }), 'a number');
      return { type: 'Number', value: token.value, loc };
    }
    if (token.type === 'var') {
      this.advance();
      return { type: 'Var', name: token.word, loc };
    }
    if (token.type === '(') {
      this.advance();
      const inner = this.parseOperand(() => this.parseExpression(), "'('");
      if (this.peek().type !== ')') throw this.expected(this.peek(), said('whatParenClose', { line: token.line, col: token.col }));
      this.advance();
      return inner;
    }
    if (token.type !== 'word') throw this.expected(token, said('whatValueStart'));
    return this.wordValue(token, loc);
  }

  wordValue(token, loc) {
    const meaning = this.meaningOf(token);
    if (!meaning) {
      if (this.procedures.has(token.word)) throw this.fail(token, said('procedureGivesNoValue', { word: token.word }), said('whatValue'));
      throw this.unknownWord(token, said('whatValue'));
    }
    if (meaning.kind === 'keyword') {
      if (token.word === 'true' || token.word === 'false') {
        this.advance();
        return { type: 'Bool', value: token.word === 'true', loc };
      }
      if (token.word === 'not') return this.parseNot();
      if (token.word === 'random') {
        this.advance();
        return { type: 'Random', max: this.parseOperand(() => this.parseUnary(), "'random'"), loc };
      }
      throw this.expected(token, said('whatValue'));
    }
    if (meaning.kind === 'action') throw this.fail(token, said('commandGivesNoValue', { text: token.text }), said('whatValue'));
    this.advance();
    if (meaning.kind === 'colour') return { type: 'Colour', name: meaning.colour, loc };
    if (meaning.kind === 'colour-sensor') {
      return { type: 'Sensor', name: 'colour-ahead?', arg: { type: 'Colour', name: meaning.colour, loc }, loc };
    }
    const node = { type: 'Sensor', name: meaning.entry.name, loc };
    if (meaning.entry.arg) {
      if (!this.startsExpression(this.peek())) throw this.expected(this.peek(), argumentAfter(meaning.entry.arg.kind, token.text));
      node.arg = this.nested(this.peek(), () => this.parseUnary());
    }
    return node;
  }
}

/** Parses behaviour-language text; throws LangError (userFacing) with line, col and expected. */
function parse(text, { source } = {}) {
  if (typeof text !== 'string') throw new TypeError('parse(text): text must be a string');
  return new Parser(tokenize(text, source), source).parseProgram();
}

/**
 * Parses a token list that `tokenize` would give for some text (ending with an 'eof' token),
 * e.g. one the evolver assembled from its grammar's pre-tokenized terminals. The tokens are
 * only read (each word's meaning is remembered on it), so a list may share token objects.
 */
function parseTokens(tokens, { source } = {}) {
  return new Parser(tokens, source).parseProgram();
}

module.exports = { parse, parseTokens };
