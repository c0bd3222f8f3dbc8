#include "commands.hpp"

int main(int argc, char** argv) { return bouncekit::app::run(argc, argv); }
