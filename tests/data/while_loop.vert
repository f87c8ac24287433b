// Appendix A: while loops are rejected in strict mode.
void main() {
    int i = 0;
    while (i < 4) { i++; }
    gl_Position = vec4(float(i));
}
