'use strict';
// The built-in arenas' titles in the IDE's other languages. English is each arena file's own
// title (the CLI prints those, so the files stay as they are); an imported or edited arena is
// the user's and keeps the title it was given.

const TITLES = {
  de: {
    maze1: 'Labyrinth I',
    maze2: 'Labyrinth II',
    maze3: 'Labyrinth III',
    colour: 'Farbenarena',
    line: 'Linienstrecke',
    'santa-fe': 'Santa-Fe-Pfad',
    'los-altos': 'Los-Altos-Hills-Pfad',
    'hampton-court': 'Irrgarten von Hampton Court',
    chevening: 'Irrgarten von Chevening House',
  },
  fr: {
    maze1: 'Labyrinthe I',
    maze2: 'Labyrinthe II',
    maze3: 'Labyrinthe III',
    colour: 'Arène des couleurs',
    line: 'Piste à suivre',
    'santa-fe': 'Piste de Santa Fe',
    'los-altos': 'Piste de Los Altos Hills',
    'hampton-court': 'Labyrinthe de Hampton Court',
    chevening: 'Labyrinthe de Chevening House',
  },
};

/**
 * What to call a built-in arena in a language.
 * @param {{name: string, title?: string}} arena a built-in arena (or its listArenas() entry)
 * @param {string} language 'en', 'de', 'fr'; any other gets the arena's own (English) title
 */
function builtInArenaTitle(arena, language) {
  const translated = TITLES[language] && TITLES[language][arena.name];
  return translated || arena.title || arena.name;
}

module.exports = { builtInArenaTitle, TITLES };
