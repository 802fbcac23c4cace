// A shared library that is not a tsun plugin.
extern "C" int not_a_plugin() {
  return 42;
}
