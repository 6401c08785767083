# consumer tests: added below
