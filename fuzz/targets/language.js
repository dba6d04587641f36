'use strict';
// The behaviour language: generated program texts in every spelling, mutated; what parses must
// compile, print and read back the same (the printer's round trip).
const lang = require('../../lang');
const { createTextGenerator } = require('../../lang/testing/random-text');
const { mutateText, isUserFacing } = require('../mutate');

const withoutLoc = (x) => JSON.stringify(x, (k, v) => (k === 'loc' ? undefined : Object.is(v, -0) ? '-0' : v));

module.exports = {
  name: 'language',
  ciCount: 400, // the fast suite's short pass: a few seconds on a loaded machine
  about: 'lang.parse, compile, print and re-parse of generated program texts',
  generate: (random) => {
    const text = createTextGenerator(random)({ noise: 0.1 });
    return random.chance(0.3) ? mutateText(text, random) : text;
  },
  run(text) {
    let ast;
    try {
      ast = lang.parse(text);
    } catch (err) {
      if (isUserFacing(err)) return 'rejected';
      throw err;
    }
    lang.compile(ast);
    const printed = lang.print(ast);
    if (withoutLoc(lang.parse(printed)) !== withoutLoc(ast)) throw new Error(`the printed program reads back differently: ${JSON.stringify(printed).slice(0, 200)}`);
    return 'accepted';
  },
};
