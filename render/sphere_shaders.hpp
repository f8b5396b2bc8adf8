#pragma once
// GLSL 4.50 sources of the sphere impostors. Each sphere is one instanced
// quad placed in front of it (towards the camera); the fragment shader
// intersects the view ray with the exact sphere, shades it and writes its
// depth. The quad is never behind the surface, so depth only grows; the
// shader says so (depth_greater) for drivers that then keep early depth
// testing (llvmpipe 22 does not, which makes fragments the main cost).
namespace capsim::render::shaders {

inline constexpr const char* kSphereVertex = R"(#version 450 core
layout(location = 0) in vec4 a_sphere;  // centre xyz, radius (um)
layout(location = 1) in vec4 a_colour;
uniform mat4 u_view;
uniform mat4 u_projection;
uniform int u_orthographic;
out vec3 v_position;                    // view space, on the quad
flat out vec3 v_centre;
flat out float v_radius;
flat out vec3 v_colour;

void main() {
  vec2 corner = vec2((gl_VertexID & 1) != 0 ? 1.0 : -1.0, (gl_VertexID & 2) != 0 ? 1.0 : -1.0);
  vec3 c = (u_view * vec4(a_sphere.xyz, 1.0)).xyz;
  float r = a_sphere.w;
  vec3 p;
  if (u_orthographic != 0) {
    p = vec3(c.xy + corner * r, c.z + r);
  } else {
    // On the plane z = c.z + r, around the point that projects onto the centre;
    // 1/cos(angle off the axis) covers the stretched silhouette.
    float front = c.z + r;
    float grow = 1.05 * length(c) / max(-c.z, 1e-6);
    p = vec3(c.xy * (front / c.z) + corner * r * grow, front);
    if (front > -1e-4) p = vec3(0.0, 0.0, 1.0);  // touches the eye: drop it
  }
  v_position = p;
  v_centre = c;
  v_radius = r;
  v_colour = a_colour.rgb;
  gl_Position = u_projection * vec4(p, 1.0);
}
)";

inline constexpr const char* kSphereFragment = R"(#version 450 core
layout(depth_greater) out float gl_FragDepth;
in vec3 v_position;
flat in vec3 v_centre;
flat in float v_radius;
flat in vec3 v_colour;
uniform mat4 u_projection;
uniform int u_orthographic;
uniform vec3 u_light;                   // view space, unit
uniform vec2 u_cue;                     // view z of the capsule's nearest and farthest points
out vec4 o_colour;

void main() {
  vec3 hit, ray;
  float r2 = v_radius * v_radius;
  if (u_orthographic != 0) {
    vec2 d = v_position.xy - v_centre.xy;
    float h = r2 - dot(d, d);
    if (h < 0.0) discard;
    hit = vec3(v_position.xy, v_centre.z + sqrt(h));
    ray = vec3(0.0, 0.0, -1.0);
  } else {
    ray = normalize(v_position);
    float b = dot(v_centre, ray);
    vec3 miss = ray * b - v_centre;     // centre to the ray's closest point
    float h = r2 - dot(miss, miss);
    if (h < 0.0) discard;
    hit = ray * (b - sqrt(h));
  }
  vec3 n = (hit - v_centre) / v_radius;
  float diffuse = max(dot(n, u_light), 0.0);
  float s = max(dot(n, normalize(u_light - ray)), 0.0);
  s *= s; s *= s; s *= s; s *= s; s *= s;  // s^32: a narrow highlight without pow()
  float deep = clamp((u_cue.x - hit.z) / (u_cue.x - u_cue.y), 0.0, 1.0);
  o_colour = vec4(v_colour * (0.32 + 0.68 * diffuse) * (1.0 - 0.3 * deep) + vec3(0.22 * s), 1.0);
  // Window depth from the projection's z and w rows (w = 1 or -z).
  float clip_z = u_projection[2][2] * hit.z + u_projection[3][2];
  float clip_w = u_orthographic != 0 ? 1.0 : -hit.z;
  gl_FragDepth = 0.5 * (clip_z / clip_w) + 0.5;
}
)";

}  // namespace capsim::render::shaders
