// Registers the Unity-compatible reporter (--reporters=unity) in the test image.
#include "unity_reporter.hpp"
