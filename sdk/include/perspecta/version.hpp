#pragma once

// Bumped whenever a change to the SDK's headers breaks binary compatibility of plugins.
#define PERSPECTA_SDK_ABI_VERSION 3
#define PERSPECTA_SDK_VERSION "0.1.0"
