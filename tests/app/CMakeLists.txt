# Qt Test suites for app/
