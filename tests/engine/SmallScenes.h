// Scenes of the engine's tests, built in code: grains A at 3 % in the
// study's box, and a smaller box for the brute-force checks of every event.
#pragma once

#include "Scene.h"
#include "Settler.h"

namespace tapsim {

// Every event checked by brute force (Numerics::checkEveryEvent).
inline const Numerics kChecked{.checkEveryEvent = true};

inline Scene standardScene(int n) {
    Scene s;
    s.grains = {0.6, 0.4, 0.5, 0.02};
    s.N = n;
    s.d = 0.01784;
    s.box.width = 1.0;
    s.fillHeight = 0.5;
    s.intensity = {{0, 0.03}};
    s.stopping.eventBudget = 3'000'000;
    return s;
}

// A smaller box with the standard disk density (half of the insertion box
// disk area), for brute-force checks.
inline Scene smallScene(int n) {
    Scene s = standardScene(n);
    s.box.width = 0.25;
    s.fillHeight = 0.125 * n / 62.0;
    return s;
}

}  // namespace tapsim
