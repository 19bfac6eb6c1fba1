// The explanation's prose and equations (MathML) in English, its texts marked with data-i18n ids
// as the static page's are (www/i18n.js translates them; tests/i18n.rs and the browser's
// shellEnglish() read them from here). Loaded when the explanation opens, not with the page: most
// visits never open it, and as part of index.html it was 4 KB of the first load (issue 20).
// Our own markup, no value in it: the [data-x] spans are filled as text (www/teach/explain.js).
export const EXPLAIN_BODY = `
        <section data-topic="hertz">
          <h3 data-i18n="explain.hertz.title">Elastic contact (Hertz)</h3>
          <p data-i18n="explain.hertz.p1">Below the yield force the sphere deforms elastically: take the load away and it springs back completely. Force and displacement follow Hertz's law, Eq. 2, with the effective modulus <i>E</i>* = <i>E</i>/(1 − γ²):</p>
          <math display="block"><mi>F</mi><mo>=</mo><mfrac><msup><mi>E</mi><mo>*</mo></msup><mn>3</mn></mfrac><msqrt><mn>2</mn><msub><mi>r</mi><mi>s</mi></msub><msup><mi>ω</mi><mn>3</mn></msup></msqrt></math>
          <p data-i18n="explain.hertz.p2">Now <span data-x="force"></span>, <span data-x="omega"></span>: <span data-x="yield-share"></span> of the yield force.</p>
        </section>
        <section data-topic="hertz">
          <h3 data-i18n="explain.stress_hertz.title">Where a sphere starts to yield</h3>
          <p data-i18n="explain.stress_hertz.p1">Below each contact the pressure spreads into the sphere. On the axis, at depth <i>z</i> below a contact of radius <i>a</i> and peak pressure <i>p</i><sub>0</sub> = 3<i>F</i>/(2π<i>a</i>²) (Johnson 1985, ch. 3):</p>
          <math display="block"><msub><mi>σ</mi><mi>z</mi></msub><mo>=</mo><mo>−</mo><mfrac><msub><mi>p</mi><mn>0</mn></msub><mrow><mn>1</mn><mo>+</mo><msup><mi>z</mi><mn>2</mn></msup><mo>/</mo><msup><mi>a</mi><mn>2</mn></msup></mrow></mfrac></math>
          <p data-i18n="explain.stress_hertz.p2">The radial stress fades faster with depth, so the shear, half their difference, peaks below the surface: here <span data-x="tau"></span> at <span data-x="tau-depth"></span> below each contact, with <span data-x="p0"></span> (about 0.31 <i>p</i><sub>0</sub> at 0.48 <i>a</i> for ν = 0.3). That is where yield starts, inside the sphere. "Stress inside the tablet", under the 3D view, maps the field.</p>
        </section>
        <section data-topic="yield">
          <h3 data-i18n="explain.yield.title">The yield point</h3>
          <p data-i18n="explain.yield.p1">Plastic flow starts when the contact pressure reaches the micro-yield strength <i>s</i><sub>y</sub>. Eq. 5 turns it into the yield displacement ω′ (<span data-x="convention"></span>):</p>
          <math display="block" data-convention="continuous"><msup><mi>ω</mi><mo>′</mo></msup><mo>=</mo><mn>2</mn><msub><mi>r</mi><mi>s</mi></msub><msup><mrow><mo>(</mo><mfrac><mrow><mi>π</mi><msub><mi>s</mi><mi>y</mi></msub></mrow><mrow><mn>2</mn><msup><mi>E</mi><mo>*</mo></msup></mrow></mfrac><mo>)</mo></mrow><mn>2</mn></msup></math>
          <math display="block" data-convention="paper"><msup><mi>ω</mi><mo>′</mo></msup><mo>=</mo><msub><mi>r</mi><mi>s</mi></msub><msup><mrow><mo>(</mo><mfrac><mrow><mi>π</mi><msub><mi>s</mi><mi>y</mi></msub></mrow><mrow><mn>2</mn><msup><mi>E</mi><mo>*</mo></msup></mrow></mfrac><mo>)</mo></mrow><mn>2</mn></msup></math>
          <p data-i18n="explain.yield.p2">Here the sphere yields at <span data-x="fy"></span> and <span data-x="wy"></span> (the green diamond on the first chart).</p>
        </section>
        <section data-topic="plastic">
          <h3 data-i18n="explain.plastic.title">Elastic–plastic flow (Antonyuk, Eq. 3)</h3>
          <p data-i18n="explain.plastic.p1">Past yield the contact flattens plastically and the force grows almost in proportion to the displacement:</p>
          <math display="block"><mi>F</mi><mo>=</mo><mfrac><mi>π</mi><mn>2</mn></mfrac><msub><mi>s</mi><mi>y</mi></msub><msub><mi>r</mi><mi>s</mi></msub><mrow><mo>[</mo><mi>ω</mi><mo>−</mo><mfrac><mn>1</mn><mn>3</mn></mfrac><msup><mrow><msup><mi>ω</mi><mo>′</mo></msup></mrow><mrow><mn>1</mn><mo>/</mo><mn>3</mn></mrow></msup><msup><mi>ω</mi><mrow><mn>2</mn><mo>/</mo><mn>3</mn></mrow></msup><mo>]</mo></mrow></math>
          <p data-i18n="explain.plastic.p2">Part of this deformation is permanent: unloading from <span data-x="force"></span> would leave <span data-x="residual"></span> and absorb <span data-x="energy"></span>.</p>
        </section>
        <section data-topic="unloading">
          <h3 data-i18n="explain.unloading.title">Unloading: elastic recovery</h3>
          <p data-i18n="explain.unloading.p1">Only the elastic part comes back. The flattened cap unloads like a Hertz contact of a larger radius <i>R</i><sub>p</sub> (science notes §3.7), so the tablet keeps a residual displacement ω<sub>p</sub>:</p>
          <math display="block"><msub><mi>ω</mi><mi>p</mi></msub><mo>=</mo><msub><mi>ω</mi><mi>max</mi></msub><mo>−</mo><mfrac><mrow><mn>3</mn><msub><mi>F</mi><mi>max</mi></msub></mrow><mrow><mn>2</mn><msup><mi>E</mi><mo>*</mo></msup><msub><mi>a</mi><mi>p</mi></msub></mrow></mfrac><mo>,</mo><mspace width="1em"></mspace><msub><mi>a</mi><mi>p</mi></msub><mo>=</mo><msqrt><msub><mi>r</mi><mi>s</mi></msub><msub><mi>ω</mi><mi>max</mi></msub><mo>/</mo><mn>2</mn></msqrt></math>
          <p data-i18n="explain.unloading.p2">Unloading from <span data-x="fmax"></span>: residual <span data-x="residual"></span>. The area of the loop between the loading and unloading curves is the energy absorbed: <span data-x="energy"></span>.</p>
        </section>
        <section data-topic="convention">
          <h3 data-i18n="explain.convention.title">Why <code>paper</code> and <code>continuous</code> differ</h3>
          <p data-i18n="explain.convention.p1">Eq. 5 as printed puts the start of Eq. 3 at a force √2 ≈ 1.41 times the Hertz force at the same displacement, so the printed curve jumps by 41 % at yield:</p>
          <math display="block"><msub><mi>F</mi><mi>ep</mi></msub><mo>(</mo><msup><mi>ω</mi><mo>′</mo></msup><mo>)</mo><mo>=</mo><mfrac><mi>π</mi><mn>3</mn></mfrac><msub><mi>s</mi><mi>y</mi></msub><msub><mi>r</mi><mi>s</mi></msub><msup><mi>ω</mi><mo>′</mo></msup><mo>=</mo><msqrt><mn>2</mn></msqrt><mspace width="0.2em"></mspace><msub><mi>F</mi><mi>e</mi></msub><mo>(</mo><msup><mi>ω</mi><mo>′</mo></msup><mo>)</mo></math>
          <p data-i18n="explain.convention.p2">The corrected form (continuous) doubles ω′ so that Hertz and Eq. 3 meet. In use now: <strong data-x="convention"></strong>.</p>
        </section>
        <section data-topic="cylinder">
          <h3 data-i18n="explain.cylinder.title">The flat-faced cylinder (Ahmat, Eq. 1)</h3>
          <p data-i18n="explain.cylinder.p1">The cylinder law is an empirical linear fit: the stroke is proportional to the force and unloading retraces loading (no yield, no loop). At the top rim:</p>
          <math display="block"><mi>Δ</mi><mo>=</mo><mo>−</mo><mfrac><mrow><mi>k</mi><mi>F</mi><mi>h</mi><mo>(</mo><mn>1</mn><mo>+</mo><mi>γ</mi><mo>)</mo></mrow><mrow><mi>A</mi><mi>E</mi></mrow></mfrac><mrow><mo>[</mo><mi>γ</mi><mfrac><msup><mi>h</mi><mn>2</mn></msup><msup><mi>c</mi><mn>2</mn></msup></mfrac><mo>−</mo><mfrac><mrow><mn>1</mn><mo>−</mo><mi>γ</mi></mrow><mn>2</mn></mfrac><mo>]</mo></mrow><mo>,</mo><mspace width="0.5em"></mspace><mi>A</mi><mo>=</mo><mi>π</mi><msup><mi>c</mi><mn>2</mn></msup><mo>,</mo><mspace width="0.5em"></mspace><mi>k</mi><mo>=</mo><mn>100</mn></math>
          <p data-i18n="explain.cylinder.p2">Now <span data-x="force"></span> shortens the tablet by <span data-x="omega"></span>.</p>
        </section>
        <section data-topic="breaking">
          <h3 data-i18n="explain.breaking.title">The breaking-force test</h3>
          <p data-i18n="explain.breaking.p1">What pharmaceutics calls “crushing a tablet” is the breaking-force test. USP &lt;1217&gt; (“Tablet breaking force”) describes it as the page does: the round tablet stands on its edge between two flat platens and is loaded across its diameter until it splits in two along the loaded diameter. The result is the <em data-i18n="explain.breaking.term">breaking force</em> in newtons; USP asks to call it that, not “hardness”, which is a different property (resistance to indentation). Ph. Eur. 2.9.8 (“Resistance to crushing of tablets”) tests 10 tablets, each in the same orientation to the force, and reports the mean, the minimum and the maximum force.</p>
          <p data-i18n="explain.breaking.p2">Now <span data-x="force"></span> of a breaking force <span data-x="fb"></span>: <span data-x="broken"></span>.</p>
        </section>
        <section data-topic="tensile">
          <h3 data-i18n="explain.tensile.title">Why tensile strength, not force alone</h3>
          <p data-i18n="explain.tensile.p1">A bigger tablet of the same material needs a bigger force to break. Loaded across its diameter, a disc is in tension across the loaded plane, almost uniformly near its centre (Hondros); the tensile stress at the centre is proportional to the force per area <i>D</i><i>t</i> of the loaded section (Hondros; Fell &amp; Newton 1970, flat-faced tablets; the tensile strength of USP &lt;1217&gt;):</p>
          <math display="block"><msub><mi>σ</mi><mi>t</mi></msub><mo>=</mo><mfrac><mrow><mn>2</mn><mi>F</mi></mrow><mrow><mi>π</mi><mi>D</mi><mi>t</mi></mrow></mfrac><mo>,</mo><mspace width="1em"></mspace><msub><mi>F</mi><mi>b</mi></msub><mo>=</mo><mfrac><mrow><mi>π</mi><mi>D</mi><mi>t</mi></mrow><mn>2</mn></mfrac><msub><mi>σ</mi><mi>ts</mi></msub></math>
          <p data-i18n="explain.tensile.p2">The tablet breaks when σ<sub>t</sub> reaches the material's tensile strength σ<sub>ts</sub>; so the tensile strength is a property of the powder and its compaction, comparable between tablets of different sizes, while the breaking force is not. Now σ<sub>t</sub> = <span data-x="sigma"></span> of σ<sub>ts</sub> = <span data-x="ts"></span>. Fell &amp; Newton assume a brittle, linear-elastic tablet that fails from its centre; a load spread over a wide contact lowers the stress at the centre (Hondros 1959), and a contact that flattens plastically moves the peak stress away from it (Procopio, Zavaliangos &amp; Cunningham 2003): either makes the value doubtful.</p>
        </section>
        <section data-topic="tensile">
          <h3 data-i18n="explain.stress_disc.title">Why it splits along the loaded diameter</h3>
          <p data-i18n="explain.stress_disc.p1">The platens press the tablet together, yet across the loaded diameter it is pulled apart. Hondros (1959) solved the disc loaded by a pressure over two arcs of half-angle α; the lab takes α from the contact half-width, sin α = <i>b</i>/<i>R</i>, and the tension at the centre is</p>
          <math display="block"><msub><mi>σ</mi><mi>x</mi></msub><mo>(</mo><mn>0</mn><mo>)</mo><mo>=</mo><mfrac><mi>F</mi><mrow><mi>π</mi><mi>R</mi><mi>t</mi></mrow></mfrac><mfrac><mrow><mi>sin</mi><mn>2</mn><mi>α</mi><mo>−</mo><mi>α</mi></mrow><mrow><mi>sin</mi><mi>α</mi></mrow></mfrac><mo>→</mo><mfrac><mrow><mn>2</mn><mi>F</mi></mrow><mrow><mi>π</mi><mi>D</mi><mi>t</mi></mrow></mfrac><mspace width="0.5em"></mspace><mtext>(α → 0)</mtext></math>
          <p data-i18n="explain.stress_disc.p2">For this flat round tablet <span data-x="centre"></span>, beside Fell &amp; Newton's <span data-x="sigma"></span>: the tension is nearly even along the loaded diameter and the material is far weaker in tension than in compression, so the crack starts near the centre and runs along that diameter. "Stress inside the tablet", under the 3D view, maps the field.</p>
        </section>
        <section data-topic="pitt">
          <h3 data-i18n="explain.pitt.title">Biconvex tablets (Pitt et al. 1988)</h3>
          <p data-i18n="explain.pitt.p1">For a round tablet with domed faces, of overall thickness <i>t</i> and band (land) thickness <i>W</i>, Pitt et al. (1988) give the tensile stress at failure as an empirical fit, valid over the range of tablet proportions it was fitted on:</p>
          <math display="block"><msub><mi>σ</mi><mi>t</mi></msub><mo>=</mo><mfrac><mrow><mn>10</mn><mi>F</mi></mrow><mrow><mi>π</mi><msup><mi>D</mi><mn>2</mn></msup></mrow></mfrac><msup><mrow><mo>(</mo><mn>2.84</mn><mfrac><mi>t</mi><mi>D</mi></mfrac><mo>−</mo><mn>0.126</mn><mfrac><mi>t</mi><mi>W</mi></mfrac><mo>+</mo><mn>3.15</mn><mfrac><mi>W</mi><mi>D</mi></mfrac><mo>+</mo><mn>0.01</mn><mo>)</mo></mrow><mrow><mo>−</mo><mn>1</mn></mrow></msup></math>
          <p data-i18n="explain.pitt.p2">Loaded along its axis instead, the crown of a biconvex tablet meets the platen as a sphere of the cup radius does, so the page uses the sphere laws there with <i>r</i><sub>s</sub> = <i>R</i><sub>cup</sub>, the radius of the dome through the rim and the crown (cup depth <i>d</i> = (<i>t</i> − <i>W</i>)/2):</p>
          <math display="block"><msub><mi>R</mi><mi>cup</mi></msub><mo>=</mo><mfrac><mrow><msup><mrow><mo>(</mo><mi>D</mi><mo>/</mo><mn>2</mn><mo>)</mo></mrow><mn>2</mn></msup><mo>+</mo><msup><mi>d</mi><mn>2</mn></msup></mrow><mrow><mn>2</mn><mi>d</mi></mrow></mfrac></math>
        </section>
        <section data-topic="elongated">
          <h3 data-i18n="explain.elongated.title">Capsule and oval tablets (Pitt &amp; Heasley 2013; flat faces: assumed)</h3>
          <p data-i18n="explain.elongated.p1">A capsule (two semicircles joined by straight sides) or an oval tablet stands on its edge, its long axis L along the platens, and is loaded across its short axis D. Pitt &amp; Heasley (2013) found by finite-element analysis that the peak tensile stress falls as the tablet is elongated and reaches a limit from L/D = 1.7, about 2/3 of that of the round tablet of the same width; for a convex-faced tablet (overall thickness t, band W):</p>
          <math display="block"><msub><mi>σ</mi><mi>t</mi></msub><mo>=</mo><mfrac><mn>2</mn><mn>3</mn></mfrac><mfrac><mrow><mn>10</mn><mi>F</mi></mrow><mrow><mi>π</mi><msup><mi>D</mi><mn>2</mn></msup></mrow></mfrac><msup><mrow><mo>(</mo><mn>2.84</mn><mfrac><mi>t</mi><mi>D</mi></mfrac><mo>−</mo><mn>0.126</mn><mfrac><mi>t</mi><mi>W</mi></mfrac><mo>+</mo><mn>3.15</mn><mfrac><mi>W</mi><mi>D</mi></mfrac><mo>+</mo><mn>0.01</mn><mo>)</mo></mrow><mrow><mo>−</mo><mn>1</mn></mrow></msup></math>
          <p data-i18n="explain.elongated.p2">A flat-faced one (W = t) takes 2/3 of Fell &amp; Newton's 2F/(πDt): the lab's own assumption, as Pitt &amp; Heasley's formula is for convex faces (an independent 2-D elasticity estimate gives 0.78–0.88 of Fell &amp; Newton for a narrow contact); USP &lt;1217&gt; remarks that capsule-shaped tablets may best be broken in a three-point flexure test. No published form is known for 1 &lt; L/D &lt; 1.7, so the page offers these shapes from L/D = 1.7. Nor does a law give the platens' approach or the contact width, and none exact or published covers the axial contact of an elongated face (Hertz's elliptical contact, Johnson 1985, ch. 4, is not built): these tablets take the breaking-force test only. Their solid is a band and two domes on non-circular boundary curves, solved with N Fourier modes and the remainder R (Eqs. 9–13, as for the paper's Fig. 3).</p>
        </section>
        <section data-topic="line">
          <h3 data-i18n="explain.line.title">The line contact at each platen</h3>
          <p data-i18n="explain.line.p1">Across a diameter, each platen touches the tablet along a line (its thickness <i>t</i>), which spreads into a narrow strip of half-width <i>b</i> (Hertz, line contact; <i>R</i> = <i>D</i>/2, <i>E</i>* as in Eq. 2):</p>
          <math display="block"><mi>b</mi><mo>=</mo><msqrt><mfrac><mrow><mn>4</mn><mi>F</mi><mi>R</mi></mrow><mrow><mi>π</mi><mi>t</mi><msup><mi>E</mi><mo>*</mo></msup></mrow></mfrac></msqrt></math>
          <p data-i18n="explain.line.p2">Now <i>b</i> = <span data-x="b"></span>. While <i>b</i> is small beside the diameter, the stress at the centre is the Fell–Newton value; a wide strip lowers it.</p>
        </section>
        <section data-topic="laws">
          <h3 data-i18n="explain.laws.title">Three laws for a sphere: Hertz, Antonyuk, Thornton–Ning</h3>
          <p data-i18n="explain.laws.p1">Below the yield point the three agree: Hertz's elastic law (Eq. 2). Above it they differ. <em>Hertz</em> stays elastic for ever. <em>Antonyuk</em> (Eq. 3, the paper's law) takes over at yield with a slope dropping to 7/9 of Hertz's there, a kink in the curve:</p>
          <math display="block"><mfrac><mrow><mi>d</mi><msub><mi>F</mi><mi>ep</mi></msub></mrow><mrow><mi>d</mi><mi>ω</mi></mrow></mfrac><msub><mo>|</mo><msup><mi>ω</mi><mo>′</mo></msup></msub><mo>=</mo><mfrac><mi>π</mi><mn>2</mn></mfrac><msub><mi>s</mi><mi>y</mi></msub><msub><mi>r</mi><mi>s</mi></msub><mrow><mo>(</mo><mn>1</mn><mo>−</mo><mfrac><mn>2</mn><mn>9</mn></mfrac><mo>)</mo></mrow><mo>=</mo><mfrac><mn>7</mn><mn>9</mn></mfrac><mspace width="0.2em"></mspace><mfrac><mrow><mi>d</mi><msub><mi>F</mi><mi>e</mi></msub></mrow><mrow><mi>d</mi><mi>ω</mi></mrow></mfrac><msub><mo>|</mo><msup><mi>ω</mi><mo>′</mo></msup></msub></math>
          <p data-i18n="explain.laws.p2"><em>Thornton–Ning</em> (1998), the elastic–perfectly-plastic law of DEM codes, adds a contact area at the yield pressure <i>p</i><sub>y</sub> per contact (<i>a</i>² = <i>R</i>δ), so its slope π<i>p</i><sub>y</sub><i>R</i> equals Hertz's at yield: no kink, and the force then grows linearly with δ:</p>
          <math display="block"><mi>F</mi><mo>=</mo><msub><mi>F</mi><mi>y</mi></msub><mo>+</mo><mi>π</mi><msub><mi>p</mi><mi>y</mi></msub><mrow><mo>(</mo><msup><mi>a</mi><mn>2</mn></msup><mo>−</mo><msubsup><mi>a</mi><mi>y</mi><mn>2</mn></msubsup><mo>)</mo></mrow></math>
          <p data-i18n="explain.laws.p3">Law in use: <strong data-x="law"></strong>. Pin a curve and switch the law to compare them.</p>
        </section>
        <section data-topic="pde">
          <h3 data-i18n="explain.pde.title">The shape: what the PDE coefficients mean</h3>
          <p data-i18n="explain.pde.p1">The tablet is a solution of the biharmonic equation (Bloor–Wilson) through four circles. Its <em data-i18n="explain.pde.spine">spine</em> A₀(u) runs up the axis; the height is what the spine climbs, Eq. 25:</p>
          <math display="block"><mi>H</mi><mo>=</mo><msub><mi>A</mi><mrow><mn>0</mn><mi>z</mi></mrow></msub><mo>(</mo><mn>1</mn><mo>)</mo><mo>−</mo><msub><mi>A</mi><mrow><mn>0</mn><mi>z</mi></mrow></msub><mo>(</mo><mn>0</mn><mo>)</mo><mo>=</mo><msub><mi>a</mi><mrow><mn>01</mn><mi>z</mi></mrow></msub><mo>+</mo><msub><mi>a</mi><mrow><mn>02</mn><mi>z</mi></mrow></msub><mo>+</mo><msub><mi>a</mi><mrow><mn>03</mn><mi>z</mi></mrow></msub></math>
          <p data-i18n="explain.pde.p2">The <em data-i18n="explain.pde.first_mode">first Fourier mode</em> at the platen end, A₁(1), is the radius of the top circle: the contact radius, Eq. 26:</p>
          <math display="block"><msub><mi>r</mi><mi>c</mi></msub><mo>=</mo><msqrt><msub><mi>A</mi><mrow><mn>1</mn><mi>x</mi></mrow></msub><msup><mrow><mo>(</mo><mn>1</mn><mo>)</mo></mrow><mn>2</mn></msup><mo>+</mo><msub><mi>A</mi><mrow><mn>1</mn><mi>y</mi></mrow></msub><msup><mrow><mo>(</mo><mn>1</mn><mo>)</mo></mrow><mn>2</mn></msup></msqrt></math>
          <p data-i18n="explain.pde.p3">Now the height is <span data-x="height"></span> and the contact radius from the PDE <span data-x="pde-rc"></span>.</p>
        </section>
`;
