"""Package data of pyengine: the files in this folder are installed as pyengine.prolog."""
