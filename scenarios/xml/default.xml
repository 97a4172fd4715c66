<?xml version="1.0"?>
<!-- default: placeholder until the scenario reader lands; replaced by the model-scale towing case. -->
<scenario>
</scenario>
