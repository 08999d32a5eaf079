// The article page's entry: loading the renderer defines <black-hole-view>.
import '../index.js';
