'use strict';
// Issue 15, point 5: the readers were made linear (the growth itself is measured by
// `evobot bench --only input-readers`); these pin down that the faster code means the same.
const lang = require('../../lang');
const { closestWord } = require('../../lang/words');
const { tokenize } = require('../../lang/tokenizer');
const { parseGrammar } = require('../../evolver/grammar');

test('words joined without spaces split at every inner ROBOT:: prefix, in one scan of the run', () => {
  const words = (text) => tokenize(text).filter((t) => t.type === 'word').map((t) => t.text);
  expect(words('ROBOT::FORWARDROBOT::LEFTrobot::RIGHT')).toEqual(['ROBOT::FORWARD', 'ROBOT::LEFT', 'robot::RIGHT']);
  expect(words('ROBOT::FORWARD ROBOT::LEFTROBOT::FORWARD [ROBOT::RIGHTROBOT::LEFT]')).toEqual(['ROBOT::FORWARD', 'ROBOT::LEFT', 'ROBOT::FORWARD', 'ROBOT::RIGHT', 'ROBOT::LEFT']);
  expect(words('xrobot::::y robot::robot::z')).toEqual(['x', 'robot::::y', 'robot::robot::z']);
  const long = lang.parse('ROBOT::FORWARD'.repeat(20000));
  expect(long.body).toHaveLength(20000);
});

test('"did you mean" is offered for typed words, not for words longer than 64 letters', () => {
  expect(closestWord('forwrd', ['forward', 'left'])).toBe('forward');
  const name = `p${'x'.repeat(70)}`;
  expect(closestWord(`${name}y`, [name])).toBeNull();
  expect(() => lang.parse(`to ${name}\nend\n${name}y`)).toThrow(/unknown word '.*'$/);
});

test('a repeated parameter is still found among 40,000', () => {
  const params = Array.from({ length: 40000 }, (_, i) => `:a${i}`);
  expect(() => lang.parse(`to f ${params.join(' ')} :a17\nend`)).toThrow("procedure 'f' has two parameters named :a17");
});

test('constants are interned once each, parameters found by name', () => {
  const compiled = lang.compile(lang.parse('set a 5\nset b 5\nset c 7\nto f :x :y\nleft :y\nset x :y\nend\nf 5 7'));
  expect([...compiled.numbers].filter((n) => n === 5 || n === 7)).toEqual([5, 7]);
  expect(Object.keys(compiled.globals).sort()).toEqual(['a', 'b', 'c']);
});

test("a run of '<' is text; '<a<b>' now reads as an unclosed <a", () => {
  expect(parseGrammar(`<s> ::= ${'<'.repeat(1000)}`).terminals).toEqual(['<'.repeat(1000)]);
  expect(() => parseGrammar('<s> ::= <a<b>\n<b> ::= x')).toThrow("expected '>' to close the non-terminal <a");
});
