#version 330 core
// Phong with a white headlight, two-sided (an open plane is lit from both sides).
in vec3 positionView;
in vec3 normalView;
uniform vec3 colour;
uniform vec4 phong;          // ambient, diffuse, specular, shininess
uniform bool orthographic;   // the eye direction is then the same for every fragment
uniform bool flatColour;     // outlines: the colour as it is, unlit
out vec4 fragColour;

void main() {
    if (flatColour) {
        fragColour = vec4(colour, 1.0);
        return;
    }
    vec3 toEye = orthographic ? vec3(0.0, 0.0, 1.0) : normalize(-positionView);
    vec3 normal = normalize(normalView);
    if (dot(normal, toEye) < 0.0) {
        normal = -normal;
    }
    float diffuse = max(dot(normal, toEye), 0.0);
    float highlight = pow(max(dot(reflect(-toEye, normal), toEye), 0.0), phong.w);
    vec3 lit = colour * (phong.x + phong.y * diffuse) + vec3(phong.z * highlight);
    fragColour = vec4(min(lit, vec3(1.0)), 1.0);
}
