# A misspelled parameter name.
fingrs: 3
