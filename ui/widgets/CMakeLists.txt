# kneering_widgets (owned by the GUI work)
