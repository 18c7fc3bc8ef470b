# kneering GUI executable (owned by the GUI work)
