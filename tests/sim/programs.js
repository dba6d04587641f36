'use strict';
// Programs the simulator tests share: the thesis's examples (as the language engineer copied
// them into examples/) and Koza's Santa Fe ant written in our language.
const fs = require('fs');
const path = require('path');
const lang = require('../../lang');

const EXAMPLES = path.join(__dirname, '..', '..', 'examples');

function example(name) {
  const file = path.join(EXAMPLES, `${name}.txt`);
  return lang.parse(fs.readFileSync(file, 'utf8'), { source: file });
}

// Koza (1992): (if-food-ahead (move) (progn3 (left) (progn2 (if-food-ahead (move) (right))
//   (progn2 (right) (progn2 (left) (right)))) (progn2 (if-food-ahead (move) (left)) (move))))
const KOZA_ANT = `
ifelse food-ahead? [ forward ] [
  left
  ifelse food-ahead? [ forward ] [ right ]
  right left right
  ifelse food-ahead? [ forward ] [ left ]
  forward
]`;

const THESIS_PROGRAMS = ['maze1-solution', 'maze2-solution', 'maze3-solution', 'listing-5-5', 'listing-5-7'];

module.exports = { example, kozaAnt: () => lang.parse(KOZA_ANT, { source: 'koza' }), THESIS_PROGRAMS, lang };
