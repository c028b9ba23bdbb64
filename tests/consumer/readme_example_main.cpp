// The main() of morph_readme_example (tests/consumer/readme_example.cmake).
// The README's embedding example is compiled as its own translation unit and
// linked into this program, which is never run: linking is the test (every
// function the example defines must find the morph symbols it calls).
int main() { return 0; }
