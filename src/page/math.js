// Math on the page is TeX in data-tex attributes, typeset once at load with
// KaTeX (bundled, fonts included: nothing comes from a CDN).

import katex from 'katex';
import 'katex/dist/katex.min.css';

export function typesetMath(root = document) {
  for (const el of root.querySelectorAll('[data-tex]')) {
    katex.render(el.dataset.tex, el, { displayMode: el.tagName === 'DIV', throwOnError: true, output: 'htmlAndMathml' });
  }
}
