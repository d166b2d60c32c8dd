// The message with which a scene text is refused ("" if it is accepted), for
// the tests of scene validation.
#pragma once

#include <string>

#include "Errors.h"
#include "SceneFile.h"

namespace tapsim {

inline std::string sceneError(const std::string& text) {
    try {
        parseScene(text, "s.json");
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

}  // namespace tapsim
