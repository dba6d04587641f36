'use strict';
// The robot panel's words in the app's three languages, kept with the panel. Elements name them
// with data-rb-i18n (text), data-rb-i18n-aria (aria-label); the language is the app's.
const WORDS = {
  en: {
    rbTitle: 'Robot', rbClose: 'Close', rbHow: 'How is the robot connected?', rbByPort: 'Port', rbByName: 'Brick name',
    rbEmulated: 'Try without a robot', rbPort: 'Port', rbName: 'Name', rbRefresh: 'Find ports', rbSpeed: 'Emulator speed',
    rbConnect: 'Connect', rbDisconnect: 'Disconnect', rbReset: 'Reset', rbSearching: 'Looking for ports…',
    rbNoPorts: 'No ports found. Pair the brick first (see “How to pair”).', rbConnecting: 'Connecting to {target}…',
    rbConnected: 'Connected to {target}.', rbNotConnected: 'Not connected.', rbLost: 'The robot connection was lost: {reason}',
    rbFailed: 'Could not connect: {message}', rbPortEmpty: 'Type or pick a port first, e.g. /dev/rfcomm0 or COM5.',
    rbNameEmpty: 'Type the brick’s name first (shown on its screen, e.g. NXT).',
    rbHintsTitle: 'Things to check', rbHints: ['Is the brick switched on, with charged batteries?', 'Is Bluetooth on (the brick shows a Bluetooth sign top left)?', 'Has the brick been paired with this computer (PIN 1234)?', 'Is it the right port? Press “Find ports” to ask every port for its brick name.', 'Is another program (or another window) using the port?'],
    rbPairing: 'How to pair', rbPairLinux: 'Linux', rbPairWindows: 'Windows', rbPairMac: 'macOS',
    rbPairLinuxText: 'Switch the brick on and make it visible (Bluetooth menu → Visibility → Visible). Run bluetoothctl: scan on, pair <address> and type the PIN 1234 (the brick asks for it too; press the orange button). Then bind a serial port: sudo rfcomm bind 0 <address> — the port is /dev/rfcomm0.',
    rbPairWindowsText: 'Settings → Bluetooth & devices → Add device → Bluetooth; pick NXT and type the PIN 1234 (confirm on the brick). Then open More Bluetooth settings → COM Ports: the “Outgoing” port (e.g. COM5) is the one to use.',
    rbPairMacText: 'System Settings → Bluetooth; connect to NXT and use the PIN 1234 (confirm on the brick). The port appears as /dev/tty.NXT-DevB (or /dev/cu.NXT-DevB).',
    rbMonitors: 'Monitors', rbBumped: 'bumped', rbDistance: 'distance', rbColour: 'colour', rbMoving: 'moving', rbTacho: 'tacho (left / right)',
    rbAngle: 'angle', rbBattery: 'battery', rbGoal: 'goal reached', rbTurns: 'turns', rbBumps: 'bumps', rbStep: 'step',
    rbYes: 'yes', rbNo: 'no', rbLow: 'low!', rbDrive: 'Drive', rbForward: 'Forward', rbBackward: 'Backward', rbLeft: 'Left', rbRight: 'Right',
    rbUntilBump: 'Until bump', rbStop: 'Stop', rbKeysHint: 'Arrow keys drive while this panel has the focus; space stops.',
    rbPlay: 'Play on robot', rbPlaying: 'Playing on the robot… step {step}', rbStopped: 'Stopped after {steps} steps.',
    rbOutcome: 'Outcome', rbOnRobot: 'robot', rbInSim: 'simulator', rbSame: 'The robot did the same as the simulator.',
    rbDiffers: 'The robot differed from the simulator in: {fields}.', rbNoProgram: 'Build a program with blocks first.',
    rbGridArena: 'A robot drives in a continuous arena, not in a grid world. Pick a maze or the colour arena.',
    rbRunFailed: 'The run on the robot stopped: {message}', rbLog: 'Log', rbPrint: 'Print state', rbClearLog: 'Clear log',
    rbErrors: 'Errors', rbNoErrors: 'No errors.', rbClearErrors: 'Clear errors', rbGraph: 'Live graph: distance (cm) per reading',
    rbStatusRegion: 'Robot status', rbGoalReached: 'goal reached', rbGoalNot: 'goal not reached', rbFitness: 'fitness',
    rbMoves: 'moves', rbObstacles: 'obstacles', rbSteps: 'steps',
    rbCalibrate: 'Calibrate (saved in the project’s robot profile)', rbCalColour: 'Colour sensor', rbCalRecord: 'Record this colour',
    rbCalTolerance: 'Tolerance (RGB)', rbCalCheck: 'Check colour', rbCalTurns: 'Turns and distance', rbCalMeasured: 'Measured (° or cm)',
    rbCalAdjust: 'Adjust', rbCalRecorded: 'Recorded {name} as ({r}, {g}, {b}).', rbCalSees: 'The sensor sees {name} ({r}, {g}, {b}).',
    rbCalBadTolerance: 'The tolerance is a whole number from 1 to 128.', rbCalMeasureTurn: 'The robot was told to turn {amount}°. Measure how far it turned, type it and press Adjust.',
    rbCalMeasureDrive: 'The robot was told to drive {amount} cm. Measure how far it went, type it and press Adjust.',
    rbCalBadMeasured: 'First turn or drive, then type what you measured (a number above 0).',
    rbCalTrack: 'Track width is now {value} mm.', rbCalWheel: 'Wheel diameter is now {value} mm.',
  },
  de: {
    rbTitle: 'Roboter', rbClose: 'Schließen', rbHow: 'Wie ist der Roboter verbunden?', rbByPort: 'Anschluss', rbByName: 'Name des Steins',
    rbEmulated: 'Ohne Roboter ausprobieren', rbPort: 'Anschluss', rbName: 'Name', rbRefresh: 'Anschlüsse suchen', rbSpeed: 'Tempo des Emulators',
    rbConnect: 'Verbinden', rbDisconnect: 'Trennen', rbReset: 'Zurücksetzen', rbSearching: 'Suche Anschlüsse…',
    rbNoPorts: 'Keine Anschlüsse gefunden. Koppel zuerst den Stein (siehe „So koppelst du“).', rbConnecting: 'Verbinde mit {target}…',
    rbConnected: 'Verbunden mit {target}.', rbNotConnected: 'Nicht verbunden.', rbLost: 'Die Verbindung zum Roboter ist weg: {reason}',
    rbFailed: 'Verbinden ging nicht: {message}', rbPortEmpty: 'Gib zuerst einen Anschluss ein, z. B. /dev/rfcomm0 oder COM5.',
    rbNameEmpty: 'Gib zuerst den Namen des Steins ein (steht auf seinem Bildschirm, z. B. NXT).',
    rbHintsTitle: 'Bitte prüfen', rbHints: ['Ist der Stein eingeschaltet und sind die Batterien voll?', 'Ist Bluetooth an (Bluetooth-Zeichen oben links)?', 'Ist der Stein mit diesem Computer gekoppelt (PIN 1234)?', 'Ist es der richtige Anschluss? „Anschlüsse suchen“ fragt jeden nach dem Namen.', 'Benutzt ein anderes Programm (oder Fenster) den Anschluss?'],
    rbPairing: 'So koppelst du', rbPairLinux: 'Linux', rbPairWindows: 'Windows', rbPairMac: 'macOS',
    rbPairLinuxText: 'Stein einschalten und sichtbar machen (Bluetooth → Sichtbarkeit → sichtbar). In bluetoothctl: scan on, pair <Adresse>, PIN 1234 eingeben (auch am Stein, orange Taste). Dann: sudo rfcomm bind 0 <Adresse> — der Anschluss ist /dev/rfcomm0.',
    rbPairWindowsText: 'Einstellungen → Bluetooth und Geräte → Gerät hinzufügen → Bluetooth; NXT wählen, PIN 1234 (am Stein bestätigen). Unter Weitere Bluetooth-Einstellungen → COM-Anschlüsse steht der „Ausgehend“-Anschluss (z. B. COM5).',
    rbPairMacText: 'Systemeinstellungen → Bluetooth; mit NXT verbinden, PIN 1234 (am Stein bestätigen). Der Anschluss heißt /dev/tty.NXT-DevB (oder /dev/cu.NXT-DevB).',
    rbMonitors: 'Anzeigen', rbBumped: 'angestoßen', rbDistance: 'Abstand', rbColour: 'Farbe', rbMoving: 'fährt', rbTacho: 'Tacho (links / rechts)',
    rbAngle: 'Winkel', rbBattery: 'Batterie', rbGoal: 'Ziel erreicht', rbTurns: 'Drehungen', rbBumps: 'Stöße', rbStep: 'Schritt',
    rbYes: 'ja', rbNo: 'nein', rbLow: 'schwach!', rbDrive: 'Fahren', rbForward: 'Vorwärts', rbBackward: 'Rückwärts', rbLeft: 'Links', rbRight: 'Rechts',
    rbUntilBump: 'Bis zum Stoß', rbStop: 'Halt', rbKeysHint: 'Pfeiltasten fahren, wenn dieser Bereich den Fokus hat; Leertaste hält an.',
    rbPlay: 'Auf dem Roboter abspielen', rbPlaying: 'Läuft auf dem Roboter… Schritt {step}', rbStopped: 'Nach {steps} Schritten angehalten.',
    rbOutcome: 'Ergebnis', rbOnRobot: 'Roboter', rbInSim: 'Simulator', rbSame: 'Der Roboter hat dasselbe getan wie der Simulator.',
    rbDiffers: 'Der Roboter war anders als der Simulator bei: {fields}.', rbNoProgram: 'Baue zuerst ein Programm aus Blöcken.',
    rbGridArena: 'Ein Roboter fährt in einer echten Arena, nicht in einer Gitterwelt. Wähle ein Labyrinth oder die Farb-Arena.',
    rbRunFailed: 'Der Lauf auf dem Roboter ist abgebrochen: {message}', rbLog: 'Protokoll', rbPrint: 'Zustand notieren', rbClearLog: 'Protokoll leeren',
    rbErrors: 'Fehler', rbNoErrors: 'Keine Fehler.', rbClearErrors: 'Fehler leeren', rbGraph: 'Live-Kurve: Abstand (cm) je Messung',
    rbStatusRegion: 'Roboterzustand', rbGoalReached: 'Ziel erreicht', rbGoalNot: 'Ziel nicht erreicht', rbFitness: 'Fitness',
    rbMoves: 'Fahrten', rbObstacles: 'Hindernisse', rbSteps: 'Schritte',
    rbCalibrate: 'Kalibrieren (im Roboterprofil des Projekts gespeichert)', rbCalColour: 'Farbsensor', rbCalRecord: 'Diese Farbe merken',
    rbCalTolerance: 'Toleranz (RGB)', rbCalCheck: 'Farbe prüfen', rbCalTurns: 'Drehungen und Strecke', rbCalMeasured: 'Gemessen (° oder cm)',
    rbCalAdjust: 'Anpassen', rbCalRecorded: '{name} gemerkt als ({r}, {g}, {b}).', rbCalSees: 'Der Sensor sieht {name} ({r}, {g}, {b}).',
    rbCalBadTolerance: 'Die Toleranz ist eine ganze Zahl von 1 bis 128.', rbCalMeasureTurn: 'Der Roboter sollte sich um {amount}° drehen. Miss, wie weit er sich gedreht hat, gib es ein und drücke Anpassen.',
    rbCalMeasureDrive: 'Der Roboter sollte {amount} cm fahren. Miss, wie weit er gefahren ist, gib es ein und drücke Anpassen.',
    rbCalBadMeasured: 'Erst drehen oder fahren, dann den Messwert eingeben (eine Zahl über 0).',
    rbCalTrack: 'Die Spurweite ist jetzt {value} mm.', rbCalWheel: 'Der Raddurchmesser ist jetzt {value} mm.',
  },
  fr: {
    rbTitle: 'Robot', rbClose: 'Fermer', rbHow: 'Comment le robot est-il relié ?', rbByPort: 'Port', rbByName: 'Nom de la brique',
    rbEmulated: 'Essayer sans robot', rbPort: 'Port', rbName: 'Nom', rbRefresh: 'Chercher les ports', rbSpeed: 'Vitesse de l’émulateur',
    rbConnect: 'Connecter', rbDisconnect: 'Déconnecter', rbReset: 'Réinitialiser', rbSearching: 'Recherche des ports…',
    rbNoPorts: 'Aucun port trouvé. Associe d’abord la brique (voir « Comment associer »).', rbConnecting: 'Connexion à {target}…',
    rbConnected: 'Connecté à {target}.', rbNotConnected: 'Pas connecté.', rbLost: 'La connexion au robot est perdue : {reason}',
    rbFailed: 'Connexion impossible : {message}', rbPortEmpty: 'Choisis d’abord un port, par ex. /dev/rfcomm0 ou COM5.',
    rbNameEmpty: 'Tape d’abord le nom de la brique (affiché sur son écran, par ex. NXT).',
    rbHintsTitle: 'À vérifier', rbHints: ['La brique est-elle allumée, avec des piles chargées ?', 'Le Bluetooth est-il activé (symbole en haut à gauche) ?', 'La brique est-elle associée à cet ordinateur (code 1234) ?', 'Est-ce le bon port ? « Chercher les ports » demande son nom à chaque port.', 'Un autre programme (ou une autre fenêtre) utilise-t-il le port ?'],
    rbPairing: 'Comment associer', rbPairLinux: 'Linux', rbPairWindows: 'Windows', rbPairMac: 'macOS',
    rbPairLinuxText: 'Allume la brique et rends-la visible (Bluetooth → Visibilité → visible). Dans bluetoothctl : scan on, pair <adresse>, code 1234 (aussi sur la brique, bouton orange). Puis : sudo rfcomm bind 0 <adresse> — le port est /dev/rfcomm0.',
    rbPairWindowsText: 'Paramètres → Bluetooth et appareils → Ajouter un appareil → Bluetooth ; choisis NXT, code 1234 (confirme sur la brique). Dans Plus de paramètres Bluetooth → Ports COM, le port « Sortant » (par ex. COM5) est le bon.',
    rbPairMacText: 'Réglages Système → Bluetooth ; connecte NXT avec le code 1234 (confirme sur la brique). Le port s’appelle /dev/tty.NXT-DevB (ou /dev/cu.NXT-DevB).',
    rbMonitors: 'Capteurs', rbBumped: 'contact', rbDistance: 'distance', rbColour: 'couleur', rbMoving: 'en mouvement', rbTacho: 'tachymètre (gauche / droite)',
    rbAngle: 'angle', rbBattery: 'batterie', rbGoal: 'but atteint', rbTurns: 'virages', rbBumps: 'chocs', rbStep: 'pas',
    rbYes: 'oui', rbNo: 'non', rbLow: 'faible !', rbDrive: 'Conduire', rbForward: 'Avancer', rbBackward: 'Reculer', rbLeft: 'Gauche', rbRight: 'Droite',
    rbUntilBump: 'Jusqu’au choc', rbStop: 'Stop', rbKeysHint: 'Les flèches conduisent quand ce panneau a le focus ; espace arrête.',
    rbPlay: 'Jouer sur le robot', rbPlaying: 'En cours sur le robot… pas {step}', rbStopped: 'Arrêté après {steps} pas.',
    rbOutcome: 'Résultat', rbOnRobot: 'robot', rbInSim: 'simulateur', rbSame: 'Le robot a fait la même chose que le simulateur.',
    rbDiffers: 'Le robot diffère du simulateur pour : {fields}.', rbNoProgram: 'Construis d’abord un programme avec des blocs.',
    rbGridArena: 'Un robot roule dans une arène continue, pas dans une grille. Choisis un labyrinthe ou l’arène des couleurs.',
    rbRunFailed: 'Le parcours sur le robot s’est arrêté : {message}', rbLog: 'Journal', rbPrint: 'Noter l’état', rbClearLog: 'Vider le journal',
    rbErrors: 'Erreurs', rbNoErrors: 'Aucune erreur.', rbClearErrors: 'Vider les erreurs', rbGraph: 'Courbe en direct : distance (cm) par mesure',
    rbStatusRegion: 'État du robot', rbGoalReached: 'but atteint', rbGoalNot: 'but non atteint', rbFitness: 'fitness',
    rbMoves: 'déplacements', rbObstacles: 'obstacles', rbSteps: 'pas',
    rbCalibrate: 'Étalonner (enregistré dans le profil du robot du projet)', rbCalColour: 'Capteur de couleur', rbCalRecord: 'Enregistrer cette couleur',
    rbCalTolerance: 'Tolérance (RVB)', rbCalCheck: 'Vérifier la couleur', rbCalTurns: 'Virages et distance', rbCalMeasured: 'Mesuré (° ou cm)',
    rbCalAdjust: 'Ajuster', rbCalRecorded: '{name} enregistré comme ({r}, {g}, {b}).', rbCalSees: 'Le capteur voit {name} ({r}, {g}, {b}).',
    rbCalBadTolerance: 'La tolérance est un nombre entier de 1 à 128.', rbCalMeasureTurn: 'Le robot devait tourner de {amount}°. Mesure de combien il a tourné, tape-le et appuie sur Ajuster.',
    rbCalMeasureDrive: 'Le robot devait avancer de {amount} cm. Mesure la distance parcourue, tape-la et appuie sur Ajuster.',
    rbCalBadMeasured: 'Fais d’abord tourner ou avancer le robot, puis tape la mesure (un nombre supérieur à 0).',
    rbCalTrack: 'La voie mesure maintenant {value} mm.', rbCalWheel: 'Le diamètre des roues est maintenant {value} mm.',
  },
};

/** @param {{language: string}} i18n the app's */
function createRobotWords(i18n) {
  const t = (key, vars = {}) => {
    const text = (WORDS[i18n.language] || WORDS.en)[key] ?? WORDS.en[key] ?? key;
    return typeof text === 'string' ? text.replace(/\{(\w+)\}/g, (_, name) => String(vars[name] ?? '')) : text;
  };
  return {
    t,
    /** Relabels every element of the panel marked with data-rb-i18n / data-rb-i18n-aria. */
    apply(root) {
      for (const el of root.querySelectorAll('[data-rb-i18n]')) el.textContent = t(el.dataset.rbI18n);
      for (const el of root.querySelectorAll('[data-rb-i18n-aria]')) el.setAttribute('aria-label', t(el.dataset.rbI18nAria));
    },
  };
}

module.exports = { createRobotWords, WORDS };
