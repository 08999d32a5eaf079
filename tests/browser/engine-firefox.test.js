// The engines set (tests/browser/engineSuite.js) in firefox.
import { engineSuite } from './engineSuite.js';

engineSuite('firefox');
