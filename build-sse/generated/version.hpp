#pragma once
#define BEDLOAD_VERSION "0.1.0"
#define BEDLOAD_GIT_DESCRIBE "573e29e-dirty"
