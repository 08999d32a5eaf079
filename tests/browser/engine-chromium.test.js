// The engines set (tests/browser/engineSuite.js) in chromium.
import { engineSuite } from './engineSuite.js';

engineSuite('chromium');
