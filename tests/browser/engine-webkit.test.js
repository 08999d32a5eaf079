// The engines set (tests/browser/engineSuite.js) in webkit.
import { engineSuite } from './engineSuite.js';

engineSuite('webkit');
