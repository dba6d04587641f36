'use strict';
// The JSON error describer: any text JSON.parse refuses gets a sentence that never throws and
// never carries a control, bidi or invisible character of the input.
const { describeJsonError } = require('../../lang/json-problem');
const { hasHidden } = require('../../lang/visible-text');
const { mutateText, randomBytes } = require('../mutate');

const SAMPLES = ['{"format":"evobot-project","title":"x","run":{"steps":3}}', '[1, 2, {"a": [true, null]}]', '{"a":"é\\u0000"}'];

module.exports = {
  name: 'json-describer',
  ciCount: 3000, // the fast suite's short pass: a few seconds on a loaded machine
  about: 'lang/json-problem describeJsonError on every text JSON.parse refuses',
  generate: (random) => (random.chance(0.2)
    ? Buffer.from(randomBytes(random, random.int(60))).toString('latin1')
    : mutateText(random.pick(SAMPLES), random, 1 + random.int(4))),
  run(text) {
    try {
      JSON.parse(text);
      return 'accepted';
    } catch (err) {
      const described = describeJsonError(text, err);
      if (typeof described.text !== 'string' || hasHidden(described.text)) throw new Error(`the description carries input bytes: ${JSON.stringify(described.text)}`);
      return 'rejected';
    }
  },
};
