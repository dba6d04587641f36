'use strict';
// The grammars shipped in grammars/, bundled as text (esbuild's text loader for .bnf) so the
// app needs no file access to offer them.
module.exports = {
  maze: require('../../../grammars/maze.bnf'),
  'colours-initial': require('../../../grammars/colours-initial.bnf'),
  'colours-example1': require('../../../grammars/colours-example1.bnf'),
  'colours-example2': require('../../../grammars/colours-example2.bnf'),
  'santa-fe': require('../../../grammars/santa-fe.bnf'),
  'grid-maze': require('../../../grammars/grid-maze.bnf'),
  'all-blocks': require('../../../grammars/all-blocks.bnf'),
};
