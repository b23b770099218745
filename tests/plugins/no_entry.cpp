// A shared library without the gouge entry point: the loader must refuse it.

extern "C" __attribute__((visibility("default"))) int not_a_gouge_plugin() { return 42; }
