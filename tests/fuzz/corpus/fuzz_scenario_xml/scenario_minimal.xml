<?xml version="1.0"?>
<!-- The shortest runnable scenario: everything at its default (no vessel, no ice). -->
<scenario/>
