// One program draws the whole scene (tablet and platens), so the first frame compiles one shader,
// as the benchmark floor does. Diffuse (Lambert) light from a key and a fill light plus ambient,
// a weak Blinn–Phong highlight, in linear colour; three-d's color_mapping() encodes for the screen.
// The cell edges of Fig. 5/6 are drawn here instead of as line geometry: `uvs` carries the
// per-vertex parity of the grid node (mesh::TriangleMesh::cell_parity), so within a cell it runs
// 0 → 1 and an edge is where it is 0 or 1; fwidth() turns that distance into screen pixels, for
// lines of constant width with a one-pixel antialiased rim (the "wireframe from barycentrics"
// technique of Bærentzen et al., "Single-pass wireframe rendering", SIGGRAPH 2006, on a grid).

uniform vec3 cameraPosition;
uniform vec4 surfaceColor;     // linear RGB, alpha
uniform vec3 keyDirection;     // unit, towards the light
uniform vec3 fillDirection;
uniform vec3 lightIntensity;   // ambient, key, fill
uniform float highlight;       // Blinn–Phong weight of the key light
uniform vec4 lineColor;        // linear RGB, strength (0: no lines)
uniform float lineWidthPx;

in vec3 pos;
in vec3 nor;
in vec4 col;
in vec2 uvs;

layout (location = 0) out vec4 outColor;

void main()
{
    vec3 n = normalize(gl_FrontFacing ? nor : -nor);
    vec3 v = normalize(cameraPosition - pos);
    vec3 h = normalize(keyDirection + v);
    float diffuse = lightIntensity.x
        + lightIntensity.y * max(dot(n, keyDirection), 0.0)
        + lightIntensity.z * max(dot(n, fillDirection), 0.0);
    float spec = highlight * pow(max(dot(n, h), 0.0), 32.0);
    vec4 base = surfaceColor * col;
    vec3 rgb = base.rgb * diffuse + vec3(spec);

    vec2 to_edge = min(uvs, 1.0 - uvs) / max(fwidth(uvs), vec2(1e-6));
    float d = min(to_edge.x, to_edge.y);
    float line = 1.0 - smoothstep(0.5 * lineWidthPx - 0.5, 0.5 * lineWidthPx + 0.5, d);
    rgb = mix(rgb, lineColor.rgb, line * lineColor.a);

    outColor = vec4(color_mapping(rgb), base.a);
}
