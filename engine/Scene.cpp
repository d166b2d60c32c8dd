#include "Scene.h"

#include <algorithm>

namespace tapsim {

double Scene::xiAt(int tap) const {
    double xi = intensity.front().xi;
    for (const auto& s : intensity)
        if (tap >= s.fromTap) xi = s.xi;
    return xi;
}

bool Scene::keepsPositionsAt(int tap) const {
    return std::binary_search(keepPositions.begin(), keepPositions.end(), tap);
}

}  // namespace tapsim
