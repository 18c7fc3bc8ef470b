# kneering_scene (owned by the rendering work)
