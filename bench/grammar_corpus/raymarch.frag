#version 330 core
precision highp float;
precision mediump int;
// Signed-distance-field ray marcher with soft shadows.

uniform vec2 uResolution;
uniform float uTime;

out vec4 fragColor;

struct Hit {
    float dist;
    int material;
};

float sdSphere(vec3 p, float r) { return length(p) - r; }

float sdBox(vec3 p, vec3 b)
{
    vec3 q = abs(p) - b;
    return length(max(q, 0.0)) + min(max(q.x, max(q.y, q.z)), 0.0);
}

Hit scene(vec3 p)
{
    float sphere = sdSphere(p - vec3(0.0, 1.0 + 0.25 * sin(uTime), 0.0), 1.0);
    float ground = p.y;
    float box = sdBox(p - vec3(2.5, 0.75, 0.0), vec3(0.75));
    Hit h = Hit(ground, 0);
    if (sphere < h.dist) h = Hit(sphere, 1);
    if (box < h.dist) { h.dist = box; h.material = 2; }
    return h;
}

vec3 calcNormal(vec3 p)
{
    const vec2 e = vec2(1e-3, 0.0);
    return normalize(vec3(
        scene(p + e.xyy).dist - scene(p - e.xyy).dist,
        scene(p + e.yxy).dist - scene(p - e.yxy).dist,
        scene(p + e.yyx).dist - scene(p - e.yyx).dist));
}

float softShadow(vec3 ro, vec3 rd, float k)
{
    float res = 1.0;
    float t = 0.02;
    for (int i = 0; i < 64; i++) {
        float h = scene(ro + rd * t).dist;
        if (h < 1e-4)
            return 0.0;
        res = min(res, k * h / t);
        t += clamp(h, 0.01, 0.5);
        if (t > 20.0) break;
    }
    return clamp(res, 0.0, 1.0);
}

void main()
{
    vec2 uv = (2.0 * gl_FragCoord.xy - uResolution) / uResolution.y;
    vec3 ro = vec3(0.0, 1.5, -5.0);
    vec3 rd = normalize(vec3(uv, 1.5));

    float t = 0.0;
    Hit h;
    int steps = 0;
    do {
        h = scene(ro + rd * t);
        t += h.dist;
        steps++;
    } while (h.dist > 1e-3 && t < 50.0 && steps < 128);

    vec3 col = vec3(0.5, 0.7, 1.0) - 0.3 * uv.y;
    if (t < 50.0) {
        vec3 p = ro + rd * t;
        vec3 n = calcNormal(p);
        vec3 l = normalize(vec3(0.6, 0.8, -0.4));
        vec3 albedo = h.material == 0 ? vec3(0.4) + 0.2 * mod(floor(p.x) + floor(p.z), 2.0)
                    : h.material == 1 ? vec3(0.9, 0.3, 0.2) : vec3(0.2, 0.5, 0.9);
        col = albedo * (0.1 + max(dot(n, l), 0.0) * softShadow(p + n * 1e-3, l, 8.0));
    }
    fragColor = vec4(sqrt(col), 1.0);
}
