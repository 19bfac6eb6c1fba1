// The explanation's structure: its sections, equations (MathML) and the elements of its prose,
// each text marked with a data-i18n id and empty here. The words come from the page's language when
// the explanation opens: English from www/i18n/en-explain.js (EN_EXPLAIN), another language from
// www/i18n/<lang>.explain.json, as templates whose {1}, {2}, … are the element's children in order
// (www/i18n.js translateDom). So a session in German carries no English prose (issue 35, bytes).
// Loaded when the explanation opens, not with the page: most visits never open it, and as part of
// index.html it was 4 KB of the first load (issue 20).
// Our own markup, no value in it: the [data-x] spans are filled as text (www/teach/explain.js).
export const EXPLAIN_BODY = `
        <section data-topic="hertz">
          <h3 data-i18n="explain.hertz.title"></h3>
          <p data-i18n="explain.hertz.p1"><i>E</i><i>E</i></p>
          <math display="block"><mi>F</mi><mo>=</mo><mfrac><msup><mi>E</mi><mo>*</mo></msup><mn>3</mn></mfrac><msqrt><mn>2</mn><msub><mi>r</mi><mi>s</mi></msub><msup><mi>ω</mi><mn>3</mn></msup></msqrt></math>
          <p data-i18n="explain.hertz.p2"><span data-x="force"></span><span data-x="omega"></span><span data-x="yield-share"></span></p>
        </section>
        <section data-topic="hertz">
          <h3 data-i18n="explain.stress_hertz.title"></h3>
          <p data-i18n="explain.stress_hertz.p1"><i>z</i><i>a</i><i>p</i><sub>0</sub><i>F</i><i>a</i></p>
          <math display="block"><msub><mi>σ</mi><mi>z</mi></msub><mo>=</mo><mo>−</mo><mfrac><msub><mi>p</mi><mn>0</mn></msub><mrow><mn>1</mn><mo>+</mo><msup><mi>z</mi><mn>2</mn></msup><mo>/</mo><msup><mi>a</mi><mn>2</mn></msup></mrow></mfrac></math>
          <p data-i18n="explain.stress_hertz.p2"><span data-x="tau"></span><span data-x="tau-depth"></span><span data-x="p0"></span><i>p</i><sub>0</sub><i>a</i></p>
        </section>
        <section data-topic="yield">
          <h3 data-i18n="explain.yield.title"></h3>
          <p data-i18n="explain.yield.p1"><i>s</i><sub>y</sub><span data-x="convention"></span></p>
          <math display="block" data-convention="continuous"><msup><mi>ω</mi><mo>′</mo></msup><mo>=</mo><mn>2</mn><msub><mi>r</mi><mi>s</mi></msub><msup><mrow><mo>(</mo><mfrac><mrow><mi>π</mi><msub><mi>s</mi><mi>y</mi></msub></mrow><mrow><mn>2</mn><msup><mi>E</mi><mo>*</mo></msup></mrow></mfrac><mo>)</mo></mrow><mn>2</mn></msup></math>
          <math display="block" data-convention="paper"><msup><mi>ω</mi><mo>′</mo></msup><mo>=</mo><msub><mi>r</mi><mi>s</mi></msub><msup><mrow><mo>(</mo><mfrac><mrow><mi>π</mi><msub><mi>s</mi><mi>y</mi></msub></mrow><mrow><mn>2</mn><msup><mi>E</mi><mo>*</mo></msup></mrow></mfrac><mo>)</mo></mrow><mn>2</mn></msup></math>
          <p data-i18n="explain.yield.p2"><span data-x="fy"></span><span data-x="wy"></span></p>
        </section>
        <section data-topic="plastic">
          <h3 data-i18n="explain.plastic.title"></h3>
          <p data-i18n="explain.plastic.p1"></p>
          <math display="block"><mi>F</mi><mo>=</mo><mfrac><mi>π</mi><mn>2</mn></mfrac><msub><mi>s</mi><mi>y</mi></msub><msub><mi>r</mi><mi>s</mi></msub><mrow><mo>[</mo><mi>ω</mi><mo>−</mo><mfrac><mn>1</mn><mn>3</mn></mfrac><msup><mrow><msup><mi>ω</mi><mo>′</mo></msup></mrow><mrow><mn>1</mn><mo>/</mo><mn>3</mn></mrow></msup><msup><mi>ω</mi><mrow><mn>2</mn><mo>/</mo><mn>3</mn></mrow></msup><mo>]</mo></mrow></math>
          <p data-i18n="explain.plastic.p2"><span data-x="force"></span><span data-x="residual"></span><span data-x="energy"></span></p>
        </section>
        <section data-topic="unloading">
          <h3 data-i18n="explain.unloading.title"></h3>
          <p data-i18n="explain.unloading.p1"><i>R</i><sub>p</sub><sub>p</sub></p>
          <math display="block"><msub><mi>ω</mi><mi>p</mi></msub><mo>=</mo><msub><mi>ω</mi><mi>max</mi></msub><mo>−</mo><mfrac><mrow><mn>3</mn><msub><mi>F</mi><mi>max</mi></msub></mrow><mrow><mn>2</mn><msup><mi>E</mi><mo>*</mo></msup><msub><mi>a</mi><mi>p</mi></msub></mrow></mfrac><mo>,</mo><mspace width="1em"></mspace><msub><mi>a</mi><mi>p</mi></msub><mo>=</mo><msqrt><msub><mi>r</mi><mi>s</mi></msub><msub><mi>ω</mi><mi>max</mi></msub><mo>/</mo><mn>2</mn></msqrt></math>
          <p data-i18n="explain.unloading.p2"><span data-x="fmax"></span><span data-x="residual"></span><span data-x="energy"></span></p>
        </section>
        <section data-topic="convention">
          <h3 data-i18n="explain.convention.title"><code>paper</code><code>continuous</code></h3>
          <p data-i18n="explain.convention.p1"></p>
          <math display="block"><msub><mi>F</mi><mi>ep</mi></msub><mo>(</mo><msup><mi>ω</mi><mo>′</mo></msup><mo>)</mo><mo>=</mo><mfrac><mi>π</mi><mn>3</mn></mfrac><msub><mi>s</mi><mi>y</mi></msub><msub><mi>r</mi><mi>s</mi></msub><msup><mi>ω</mi><mo>′</mo></msup><mo>=</mo><msqrt><mn>2</mn></msqrt><mspace width="0.2em"></mspace><msub><mi>F</mi><mi>e</mi></msub><mo>(</mo><msup><mi>ω</mi><mo>′</mo></msup><mo>)</mo></math>
          <p data-i18n="explain.convention.p2"><strong data-x="convention"></strong></p>
        </section>
        <section data-topic="cylinder">
          <h3 data-i18n="explain.cylinder.title"></h3>
          <p data-i18n="explain.cylinder.p1"></p>
          <math display="block"><mi>Δ</mi><mo>=</mo><mo>−</mo><mfrac><mrow><mi>k</mi><mi>F</mi><mi>h</mi><mo>(</mo><mn>1</mn><mo>+</mo><mi>γ</mi><mo>)</mo></mrow><mrow><mi>A</mi><mi>E</mi></mrow></mfrac><mrow><mo>[</mo><mi>γ</mi><mfrac><msup><mi>h</mi><mn>2</mn></msup><msup><mi>c</mi><mn>2</mn></msup></mfrac><mo>−</mo><mfrac><mrow><mn>1</mn><mo>−</mo><mi>γ</mi></mrow><mn>2</mn></mfrac><mo>]</mo></mrow><mo>,</mo><mspace width="0.5em"></mspace><mi>A</mi><mo>=</mo><mi>π</mi><msup><mi>c</mi><mn>2</mn></msup><mo>,</mo><mspace width="0.5em"></mspace><mi>k</mi><mo>=</mo><mn>100</mn></math>
          <p data-i18n="explain.cylinder.p2"><span data-x="force"></span><span data-x="omega"></span></p>
        </section>
        <section data-topic="breaking">
          <h3 data-i18n="explain.breaking.title"></h3>
          <p data-i18n="explain.breaking.p1"><em data-i18n="explain.breaking.term"></em></p>
          <p data-i18n="explain.breaking.p2"><span data-x="force"></span><span data-x="fb"></span><span data-x="broken"></span></p>
        </section>
        <section data-topic="tensile">
          <h3 data-i18n="explain.tensile.title"></h3>
          <p data-i18n="explain.tensile.p1"><i>D</i><i>t</i></p>
          <math display="block"><msub><mi>σ</mi><mi>t</mi></msub><mo>=</mo><mfrac><mrow><mn>2</mn><mi>F</mi></mrow><mrow><mi>π</mi><mi>D</mi><mi>t</mi></mrow></mfrac><mo>,</mo><mspace width="1em"></mspace><msub><mi>F</mi><mi>b</mi></msub><mo>=</mo><mfrac><mrow><mi>π</mi><mi>D</mi><mi>t</mi></mrow><mn>2</mn></mfrac><msub><mi>σ</mi><mi>ts</mi></msub></math>
          <p data-i18n="explain.tensile.p2"><sub>t</sub><sub>ts</sub><sub>t</sub><span data-x="sigma"></span><sub>ts</sub><span data-x="ts"></span></p>
        </section>
        <section data-topic="tensile">
          <h3 data-i18n="explain.stress_disc.title"></h3>
          <p data-i18n="explain.stress_disc.p1"><i>b</i><i>R</i></p>
          <math display="block"><msub><mi>σ</mi><mi>x</mi></msub><mo>(</mo><mn>0</mn><mo>)</mo><mo>=</mo><mfrac><mi>F</mi><mrow><mi>π</mi><mi>R</mi><mi>t</mi></mrow></mfrac><mfrac><mrow><mi>sin</mi><mn>2</mn><mi>α</mi><mo>−</mo><mi>α</mi></mrow><mrow><mi>sin</mi><mi>α</mi></mrow></mfrac><mo>→</mo><mfrac><mrow><mn>2</mn><mi>F</mi></mrow><mrow><mi>π</mi><mi>D</mi><mi>t</mi></mrow></mfrac><mspace width="0.5em"></mspace><mtext>(α → 0)</mtext></math>
          <p data-i18n="explain.stress_disc.p2"><span data-x="centre"></span><span data-x="sigma"></span></p>
        </section>
        <section data-topic="pitt">
          <h3 data-i18n="explain.pitt.title"></h3>
          <p data-i18n="explain.pitt.p1"><i>t</i><i>W</i></p>
          <math display="block"><msub><mi>σ</mi><mi>t</mi></msub><mo>=</mo><mfrac><mrow><mn>10</mn><mi>F</mi></mrow><mrow><mi>π</mi><msup><mi>D</mi><mn>2</mn></msup></mrow></mfrac><msup><mrow><mo>(</mo><mn>2.84</mn><mfrac><mi>t</mi><mi>D</mi></mfrac><mo>−</mo><mn>0.126</mn><mfrac><mi>t</mi><mi>W</mi></mfrac><mo>+</mo><mn>3.15</mn><mfrac><mi>W</mi><mi>D</mi></mfrac><mo>+</mo><mn>0.01</mn><mo>)</mo></mrow><mrow><mo>−</mo><mn>1</mn></mrow></msup></math>
          <p data-i18n="explain.pitt.p2"><i>r</i><sub>s</sub><i>R</i><sub>cup</sub><i>d</i><i>t</i><i>W</i></p>
          <math display="block"><msub><mi>R</mi><mi>cup</mi></msub><mo>=</mo><mfrac><mrow><msup><mrow><mo>(</mo><mi>D</mi><mo>/</mo><mn>2</mn><mo>)</mo></mrow><mn>2</mn></msup><mo>+</mo><msup><mi>d</mi><mn>2</mn></msup></mrow><mrow><mn>2</mn><mi>d</mi></mrow></mfrac></math>
        </section>
        <section data-topic="elongated">
          <h3 data-i18n="explain.elongated.title"></h3>
          <p data-i18n="explain.elongated.p1"></p>
          <math display="block"><msub><mi>σ</mi><mi>t</mi></msub><mo>=</mo><mfrac><mn>2</mn><mn>3</mn></mfrac><mfrac><mrow><mn>10</mn><mi>F</mi></mrow><mrow><mi>π</mi><msup><mi>D</mi><mn>2</mn></msup></mrow></mfrac><msup><mrow><mo>(</mo><mn>2.84</mn><mfrac><mi>t</mi><mi>D</mi></mfrac><mo>−</mo><mn>0.126</mn><mfrac><mi>t</mi><mi>W</mi></mfrac><mo>+</mo><mn>3.15</mn><mfrac><mi>W</mi><mi>D</mi></mfrac><mo>+</mo><mn>0.01</mn><mo>)</mo></mrow><mrow><mo>−</mo><mn>1</mn></mrow></msup></math>
          <p data-i18n="explain.elongated.p2"></p>
        </section>
        <section data-topic="line">
          <h3 data-i18n="explain.line.title"></h3>
          <p data-i18n="explain.line.p1"><i>t</i><i>b</i><i>R</i><i>D</i><i>E</i></p>
          <math display="block"><mi>b</mi><mo>=</mo><msqrt><mfrac><mrow><mn>4</mn><mi>F</mi><mi>R</mi></mrow><mrow><mi>π</mi><mi>t</mi><msup><mi>E</mi><mo>*</mo></msup></mrow></mfrac></msqrt></math>
          <p data-i18n="explain.line.p2"><i>b</i><span data-x="b"></span><i>b</i></p>
        </section>
        <section data-topic="laws">
          <h3 data-i18n="explain.laws.title"></h3>
          <p data-i18n="explain.laws.p1"><em>Hertz</em><em>Antonyuk</em></p>
          <math display="block"><mfrac><mrow><mi>d</mi><msub><mi>F</mi><mi>ep</mi></msub></mrow><mrow><mi>d</mi><mi>ω</mi></mrow></mfrac><msub><mo>|</mo><msup><mi>ω</mi><mo>′</mo></msup></msub><mo>=</mo><mfrac><mi>π</mi><mn>2</mn></mfrac><msub><mi>s</mi><mi>y</mi></msub><msub><mi>r</mi><mi>s</mi></msub><mrow><mo>(</mo><mn>1</mn><mo>−</mo><mfrac><mn>2</mn><mn>9</mn></mfrac><mo>)</mo></mrow><mo>=</mo><mfrac><mn>7</mn><mn>9</mn></mfrac><mspace width="0.2em"></mspace><mfrac><mrow><mi>d</mi><msub><mi>F</mi><mi>e</mi></msub></mrow><mrow><mi>d</mi><mi>ω</mi></mrow></mfrac><msub><mo>|</mo><msup><mi>ω</mi><mo>′</mo></msup></msub></math>
          <p data-i18n="explain.laws.p2"><em>Thornton–Ning</em><i>p</i><sub>y</sub><i>a</i><i>R</i><i>p</i><sub>y</sub><i>R</i></p>
          <math display="block"><mi>F</mi><mo>=</mo><msub><mi>F</mi><mi>y</mi></msub><mo>+</mo><mi>π</mi><msub><mi>p</mi><mi>y</mi></msub><mrow><mo>(</mo><msup><mi>a</mi><mn>2</mn></msup><mo>−</mo><msubsup><mi>a</mi><mi>y</mi><mn>2</mn></msubsup><mo>)</mo></mrow></math>
          <p data-i18n="explain.laws.p3"><strong data-x="law"></strong></p>
        </section>
        <section data-topic="pde">
          <h3 data-i18n="explain.pde.title"></h3>
          <p data-i18n="explain.pde.p1"><em data-i18n="explain.pde.spine"></em></p>
          <math display="block"><mi>H</mi><mo>=</mo><msub><mi>A</mi><mrow><mn>0</mn><mi>z</mi></mrow></msub><mo>(</mo><mn>1</mn><mo>)</mo><mo>−</mo><msub><mi>A</mi><mrow><mn>0</mn><mi>z</mi></mrow></msub><mo>(</mo><mn>0</mn><mo>)</mo><mo>=</mo><msub><mi>a</mi><mrow><mn>01</mn><mi>z</mi></mrow></msub><mo>+</mo><msub><mi>a</mi><mrow><mn>02</mn><mi>z</mi></mrow></msub><mo>+</mo><msub><mi>a</mi><mrow><mn>03</mn><mi>z</mi></mrow></msub></math>
          <p data-i18n="explain.pde.p2"><em data-i18n="explain.pde.first_mode"></em></p>
          <math display="block"><msub><mi>r</mi><mi>c</mi></msub><mo>=</mo><msqrt><msub><mi>A</mi><mrow><mn>1</mn><mi>x</mi></mrow></msub><msup><mrow><mo>(</mo><mn>1</mn><mo>)</mo></mrow><mn>2</mn></msup><mo>+</mo><msub><mi>A</mi><mrow><mn>1</mn><mi>y</mi></mrow></msub><msup><mrow><mo>(</mo><mn>1</mn><mo>)</mo></mrow><mn>2</mn></msup></msqrt></math>
          <p data-i18n="explain.pde.p3"><span data-x="height"></span><span data-x="pde-rc"></span></p>
        </section>
`;
